#pragma once
// Mechanics.Translational.Sensors.PowerSensor: ideal sensor of the power
// transmitted through a flange pair (MSL 4.0).
//   connectors  flange_a (Flange_a), flange_b (Flange_b);
//               power (Blocks.Interfaces.RealOutput) [W]
//   equations   0 = flange_a.f + flange_b.f;  flange_a.s = flange_b.s;
//               power = flange_a.f*der(flange_a.s)
#include "domains/blocks/RealSignal.hpp"
#include "domains/mechanics/signals.hpp"
#include "domains/mechanics/translational/PartialSensors.hpp"

namespace causeway::components::translational {

class PowerSensor : public domains::translational::PartialRelativeSensor {
 public:
  PowerSensor() {
    power = domains::mechanics::describe_signal(connector<domains::blocks::RealOutput>("power"),
                                                "W", "Power in flange flange_a as output signal");
  }
  void equations(model::Equations& eq) const override {
    PartialRelativeSensor::equations(eq);
    eq.add(flange_a.s == flange_b.s);
    eq.add(power == flange_a.f * der(flange_a.s));
  }

 private:
  model::Expr power;
};

}  // namespace causeway::components::translational
