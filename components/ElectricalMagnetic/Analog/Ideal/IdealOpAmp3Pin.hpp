#pragma once
// ElectricalMagnetic.Analog.Ideal.IdealOpAmp3Pin: ideal operational amplifier
// (norator-nullator pair), but 3 pins (MSL 4.0).
//   connectors  in_p (PositivePin)  positive (non-inverting) input
//               in_n (NegativePin)  negative (inverting) input
//               out  (PositivePin)  output
//   equations   in_p.v = in_n.v;  in_p.i = 0;  in_n.i = 0
// The inputs are a nullator (no voltage, no current); the output takes any
// voltage and any current (a norator to ground), which the surrounding
// feedback network fixes: with R1 from the source to in_n and R2 from in_n to
// out, and in_p grounded, out.v = -R2/R1*v_source.
#include "core/model/component.hpp"
#include "domains/electrical/Pin.hpp"

namespace causeway::components::electrical {

class IdealOpAmp3Pin : public model::Component {
 public:
  IdealOpAmp3Pin();
  void equations(model::Equations& eq) const override;

 private:
  domains::electrical::PositivePin& in_p;
  domains::electrical::NegativePin& in_n;
  domains::electrical::PositivePin& out;
};

}  // namespace causeway::components::electrical
