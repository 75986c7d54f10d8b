#pragma once
// Mechanics.Rotational.Sensors.TorqueSensor: ideal sensor of the torque
// transmitted between two flanges (MSL 4.0).
//   connectors  flange_a (Flange_a), flange_b (Flange_b);
//               tau (Blocks.Interfaces.RealOutput) [N.m]
//   equations   0 = flange_a.tau + flange_b.tau;  flange_a.phi = flange_b.phi;
//               flange_a.tau = tau
#include "domains/blocks/RealSignal.hpp"
#include "domains/mechanics/rotational/PartialSensors.hpp"
#include "domains/mechanics/signals.hpp"

namespace causeway::components::rotational {

class TorqueSensor : public domains::rotational::PartialRelativeSensor {
 public:
  TorqueSensor() {
    tau = domains::mechanics::describe_signal(connector<domains::blocks::RealOutput>("tau"), "N.m",
                                              "Torque in flange flange_a and flange_b (tau = "
                                              "flange_a.tau = -flange_b.tau) as output signal");
  }
  void equations(model::Equations& eq) const override {
    PartialRelativeSensor::equations(eq);
    eq.add(flange_a.phi == flange_b.phi);
    eq.add(flange_a.tau == tau);
  }

 private:
  model::Expr tau;
};

}  // namespace causeway::components::rotational
