#include "components/Blocks/Discrete/Sampler.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::blocks {

using symbolic::Expr;
using symbolic::Op;

void Sampler::equations(model::Equations& eq) const {
  Expr fire = Expr::create(Op::Or, {sample_trigger(), Expr::create(Op::Initial, {})});
  eq.add(y == if_then_else(fire, u, pre(y)));
}

CAUSEWAY_COMPONENT(Sampler, "Blocks.Discrete.Sampler",
                   "Ideal sampling of continuous signals: y = u at startTime + k*samplePeriod");

}  // namespace causeway::components::blocks
