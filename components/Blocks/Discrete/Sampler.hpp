#pragma once
// Blocks.Discrete.Sampler: ideal sampling of continuous signals (MSL 4.0).
//   connectors  u (RealInput), y (RealOutput, discrete)
//   parameters  samplePeriod [s] = 0.1   sample period of component
//               startTime [s] = 0        first sample time instant
//   equations   when {sample(startTime, samplePeriod), initial()} then y = u
//               stated as  y = if sample(...) or initial() then u else pre(y)
#include "components/Blocks/Discrete/discrete_block.hpp"

namespace causeway::components::blocks {

class Sampler : public DiscreteSISO {
 public:
  Sampler() { make_output_discrete(0.0); }
  void equations(model::Equations& eq) const override;
};

}  // namespace causeway::components::blocks
