#include "components/Blocks/Discrete/TriggeredSampler.hpp"

#include "core/common/error.hpp"
#include "core/model/registry.hpp"

namespace causeway::components::blocks {

using symbolic::Expr;
using symbolic::Op;

TriggeredSampler::TriggeredSampler() : trigger(connector<domains::blocks::BooleanInput>("trigger")) {
  y_start = parameter("y_start", "", 0.0, "Initial value of output signal");
  // y is assigned at events only (a Real assigned in a when clause is discrete).
  model::Component* y_connector = find_child("y");
  if (!y_connector || y_connector->variables().size() != 1)
    internal_error("TriggeredSampler: no output connector y");
  model::Variable& value = *y_connector->variables().front();
  value.variability = model::Variability::Discrete;
  value.start = y_start;
}

void TriggeredSampler::equations(model::Equations& eq) const {
  Expr not_initial = Expr::create(Op::Not, {Expr::create(Op::Initial, {})});
  Expr fire = Expr::create(Op::And, {Expr::create(Op::Edge, {trigger.value}), not_initial});
  eq.add(y == if_then_else(fire, u, pre(y)));
}

CAUSEWAY_COMPONENT(TriggeredSampler, "Blocks.Discrete.TriggeredSampler",
                   "Triggered sampling of continuous signals: y = u when trigger becomes true");

}  // namespace causeway::components::blocks
