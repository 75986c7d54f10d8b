#pragma once
// Mechanics.Rotational.Sensors.AngleSensor: ideal sensor of the absolute
// flange angle (MSL 4.0).
//   connectors  flange (Flange_a); phi (Blocks.Interfaces.RealOutput) [rad]
//   equations   0 = flange.tau;  phi = flange.phi
#include "domains/blocks/RealSignal.hpp"
#include "domains/mechanics/rotational/PartialSensors.hpp"
#include "domains/mechanics/signals.hpp"

namespace causeway::components::rotational {

class AngleSensor : public domains::rotational::PartialAbsoluteSensor {
 public:
  AngleSensor() {
    phi = domains::mechanics::describe_signal(connector<domains::blocks::RealOutput>("phi"), "rad",
                                              "Absolute angle of flange as output signal");
  }
  void equations(model::Equations& eq) const override {
    PartialAbsoluteSensor::equations(eq);
    eq.add(phi == flange.phi);
  }

 private:
  model::Expr phi;
};

}  // namespace causeway::components::rotational
