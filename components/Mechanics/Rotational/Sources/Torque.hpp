#pragma once
// Mechanics.Rotational.Sources.Torque: input signal acting as external torque
// on a flange (MSL 4.0, useSupport = false).
//   connectors  flange (Flange_b); tau (Blocks.Interfaces.RealInput) [N.m]
//   equations   flange.tau = -tau
// A positive tau accelerates the flange in the positive direction.
#include "domains/blocks/RealSignal.hpp"
#include "domains/mechanics/rotational/PartialTorque.hpp"
#include "domains/mechanics/signals.hpp"

namespace causeway::components::rotational {

class Torque : public domains::rotational::PartialElementaryOneFlangeAndSupport2 {
 public:
  Torque() {
    tau =
        domains::mechanics::describe_signal(connector<domains::blocks::RealInput>("tau"), "N.m",
                                            "Accelerating torque acting at flange (= -flange.tau)");
  }
  void equations(model::Equations& eq) const override { eq.add(flange.tau == -tau); }

 private:
  model::Expr tau;
};

}  // namespace causeway::components::rotational
