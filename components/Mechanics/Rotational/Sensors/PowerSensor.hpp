#pragma once
// Mechanics.Rotational.Sensors.PowerSensor: ideal sensor of the power
// transmitted through a flange pair (MSL 4.0).
//   connectors  flange_a (Flange_a), flange_b (Flange_b);
//               power (Blocks.Interfaces.RealOutput) [W]
//   equations   0 = flange_a.tau + flange_b.tau;  flange_a.phi = flange_b.phi;
//               power = flange_a.tau*der(flange_a.phi)
#include "domains/blocks/RealSignal.hpp"
#include "domains/mechanics/rotational/PartialSensors.hpp"
#include "domains/mechanics/signals.hpp"

namespace causeway::components::rotational {

class PowerSensor : public domains::rotational::PartialRelativeSensor {
 public:
  PowerSensor() {
    power = domains::mechanics::describe_signal(connector<domains::blocks::RealOutput>("power"),
                                                "W", "Power in flange flange_a as output signal");
  }
  void equations(model::Equations& eq) const override {
    PartialRelativeSensor::equations(eq);
    eq.add(flange_a.phi == flange_b.phi);
    eq.add(power == flange_a.tau * der(flange_a.phi));
  }

 private:
  model::Expr power;
};

}  // namespace causeway::components::rotational
