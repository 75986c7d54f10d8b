#pragma once
// Mechanics.Translational.Sensors.PositionSensor: ideal sensor of the absolute
// position of a flange (MSL 4.0).
//   connectors  flange (Flange_a); s (Blocks.Interfaces.RealOutput) [m]
//   equations   0 = flange.f;  s = flange.s
#include "domains/blocks/RealSignal.hpp"
#include "domains/mechanics/signals.hpp"
#include "domains/mechanics/translational/PartialSensors.hpp"

namespace causeway::components::translational {

class PositionSensor : public domains::translational::PartialAbsoluteSensor {
 public:
  PositionSensor() {
    s = domains::mechanics::describe_signal(connector<domains::blocks::RealOutput>("s"), "m",
                                            "Absolute position of flange as output signal");
  }
  void equations(model::Equations& eq) const override {
    PartialAbsoluteSensor::equations(eq);
    eq.add(s == flange.s);
  }

 private:
  model::Expr s;
};

}  // namespace causeway::components::translational
