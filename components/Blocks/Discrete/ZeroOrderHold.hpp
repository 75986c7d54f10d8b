#pragma once
// Blocks.Discrete.ZeroOrderHold: zero order hold of a sampled-data system (MSL 4.0).
//   connectors  u (RealInput), y (RealOutput)
//   parameters  samplePeriod [s] = 0.1   sample period of component
//               startTime [s] = 0        first sample time instant
//   variables   ySample (discrete, start 0)  sampled input
//   equations   when {sample(startTime, samplePeriod), initial()} then ySample = u
//                 (stated as ySample = if sample(...) or initial() then u else pre(ySample))
//               y = pre(ySample)   (an infinitesimal delay that breaks algebraic loops)
#include "components/Blocks/Discrete/discrete_block.hpp"

namespace causeway::components::blocks {

class ZeroOrderHold : public DiscreteSISO {
 public:
  ZeroOrderHold() {
    ySample = discrete_variable("ySample", "", {.start = 0.0, .fixed = true,
                                               .description = "Sampled input signal"});
  }
  void equations(model::Equations& eq) const override;

 private:
  model::Expr ySample;
};

}  // namespace causeway::components::blocks
