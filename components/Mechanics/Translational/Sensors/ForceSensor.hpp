#pragma once
// Mechanics.Translational.Sensors.ForceSensor: ideal sensor of the force
// transmitted between two flanges (MSL 4.0).
//   connectors  flange_a (Flange_a), flange_b (Flange_b);
//               f (Blocks.Interfaces.RealOutput) [N]
//   equations   0 = flange_a.f + flange_b.f;  flange_a.s = flange_b.s;  flange_a.f = f
#include "domains/blocks/RealSignal.hpp"
#include "domains/mechanics/signals.hpp"
#include "domains/mechanics/translational/PartialSensors.hpp"

namespace causeway::components::translational {

class ForceSensor : public domains::translational::PartialRelativeSensor {
 public:
  ForceSensor() {
    f = domains::mechanics::describe_signal(
        connector<domains::blocks::RealOutput>("f"), "N",
        "Force in flange_a and flange_b (f = flange_a.f = -flange_b.f)");
  }
  void equations(model::Equations& eq) const override {
    PartialRelativeSensor::equations(eq);
    eq.add(flange_a.s == flange_b.s);
    eq.add(flange_a.f == f);
  }

 private:
  model::Expr f;
};

}  // namespace causeway::components::translational
