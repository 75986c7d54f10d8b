#include "components/ElectricalMagnetic/Analog/Ideal/IdealOpAmp3Pin.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

IdealOpAmp3Pin::IdealOpAmp3Pin()
    : in_p(connector<domains::electrical::PositivePin>("in_p")),
      in_n(connector<domains::electrical::NegativePin>("in_n")),
      out(connector<domains::electrical::PositivePin>("out")) {}

void IdealOpAmp3Pin::equations(model::Equations& eq) const {
  eq.add(in_p.v == in_n.v);
  eq.add(in_p.i == 0.0);
  eq.add(in_n.i == 0.0);
}

CAUSEWAY_COMPONENT(IdealOpAmp3Pin, "ElectricalMagnetic.Analog.Ideal.IdealOpAmp3Pin",
                   "Ideal operational amplifier (norator-nullator pair), 3 pins: in_p.v = in_n.v, "
                   "no input current, any output voltage and current");

}  // namespace causeway::components::electrical
