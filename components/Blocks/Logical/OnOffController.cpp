#include "components/Blocks/Logical/OnOffController.hpp"

#include "components/Blocks/Logical/boolean_start.hpp"
#include "core/model/registry.hpp"
#include "domains/blocks/BooleanSignal.hpp"
#include "domains/blocks/RealSignal.hpp"

namespace causeway::components::blocks {

using symbolic::Expr;
using symbolic::Op;

OnOffController::OnOffController()
    : reference(connector<domains::blocks::RealInput>("reference").value),
      u(connector<domains::blocks::RealInput>("u").value),
      y(connector<domains::blocks::BooleanOutput>("y").value) {
  bandwidth = parameter("bandwidth", "", 0.1, "Bandwidth around reference signal");
  pre_y_start = boolean_parameter("pre_y_start", false, "Value of pre(y) at initial time");
  set_output_start(*this, "y", pre_y_start);
}

void OnOffController::equations(model::Equations& eq) const {
  Expr stay_on = Expr::create(Op::And, {pre(y), less(u, reference + bandwidth / 2.0)});
  eq.add(y == Expr::create(Op::Or, {stay_on, less(u, reference - bandwidth / 2.0)}));
}

CAUSEWAY_COMPONENT(OnOffController, "Blocks.Logical.OnOffController",
                   "On-off controller: y switches on below reference - bandwidth/2, off above "
                   "reference + bandwidth/2");

}  // namespace causeway::components::blocks
