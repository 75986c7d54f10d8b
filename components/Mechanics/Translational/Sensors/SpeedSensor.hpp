#pragma once
// Mechanics.Translational.Sensors.SpeedSensor: ideal sensor of the absolute
// velocity of a flange (MSL 4.0).
//   connectors  flange (Flange_a); v (Blocks.Interfaces.RealOutput) [m/s]
//   equations   0 = flange.f;  v = der(flange.s)
#include "domains/blocks/RealSignal.hpp"
#include "domains/mechanics/signals.hpp"
#include "domains/mechanics/translational/PartialSensors.hpp"

namespace causeway::components::translational {

class SpeedSensor : public domains::translational::PartialAbsoluteSensor {
 public:
  SpeedSensor() {
    v = domains::mechanics::describe_signal(connector<domains::blocks::RealOutput>("v"), "m/s",
                                            "Absolute velocity of flange as output signal");
  }
  void equations(model::Equations& eq) const override {
    PartialAbsoluteSensor::equations(eq);
    eq.add(v == der(flange.s));
  }

 private:
  model::Expr v;
};

}  // namespace causeway::components::translational
