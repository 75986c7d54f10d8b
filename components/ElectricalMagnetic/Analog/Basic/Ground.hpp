#pragma once
// ElectricalMagnetic.Analog.Basic.Ground: the reference potential (MSL 4.0).
//   connectors  p (Pin)
//   equations   p.v = 0
// Every electrical circuit needs at least one Ground.
#include "core/model/component.hpp"
#include "domains/electrical/Pin.hpp"

namespace causeway::components::electrical {

class Ground : public model::Component {
 public:
  Ground() : p(connector<domains::electrical::Pin>("p")) {}
  void equations(model::Equations& eq) const override { eq.add(p.v == 0.0); }

 private:
  domains::electrical::Pin& p;
};

}  // namespace causeway::components::electrical
