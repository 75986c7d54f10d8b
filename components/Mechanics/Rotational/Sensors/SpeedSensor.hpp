#pragma once
// Mechanics.Rotational.Sensors.SpeedSensor: ideal sensor of the absolute
// angular velocity of a flange (MSL 4.0).
//   connectors  flange (Flange_a); w (Blocks.Interfaces.RealOutput) [rad/s]
//   equations   0 = flange.tau;  w = der(flange.phi)
#include "domains/blocks/RealSignal.hpp"
#include "domains/mechanics/rotational/PartialSensors.hpp"
#include "domains/mechanics/signals.hpp"

namespace causeway::components::rotational {

class SpeedSensor : public domains::rotational::PartialAbsoluteSensor {
 public:
  SpeedSensor() {
    w = domains::mechanics::describe_signal(connector<domains::blocks::RealOutput>("w"), "rad/s",
                                            "Absolute angular velocity of flange as output signal");
  }
  void equations(model::Equations& eq) const override {
    PartialAbsoluteSensor::equations(eq);
    eq.add(w == der(flange.phi));
  }

 private:
  model::Expr w;
};

}  // namespace causeway::components::rotational
