#pragma once
// Mechanics.Translational.Sensors.AccSensor: ideal sensor of the absolute
// acceleration of a flange (MSL 4.0).
//   connectors  flange (Flange_a); a (Blocks.Interfaces.RealOutput) [m/s2]
//   variables   v [m/s]   absolute velocity of flange
//   equations   0 = flange.f;  v = der(flange.s);  a = der(v)
#include "domains/blocks/RealSignal.hpp"
#include "domains/mechanics/signals.hpp"
#include "domains/mechanics/translational/PartialSensors.hpp"

namespace causeway::components::translational {

class AccSensor : public domains::translational::PartialAbsoluteSensor {
 public:
  AccSensor() {
    v = variable("v", "m/s", {.description = "Absolute velocity of flange"});
    a = domains::mechanics::describe_signal(connector<domains::blocks::RealOutput>("a"), "m/s2",
                                            "Absolute acceleration of flange as output signal");
  }
  void equations(model::Equations& eq) const override {
    PartialAbsoluteSensor::equations(eq);
    eq.add(v == der(flange.s));
    eq.add(a == der(v));
  }

 private:
  model::Expr v, a;
};

}  // namespace causeway::components::translational
