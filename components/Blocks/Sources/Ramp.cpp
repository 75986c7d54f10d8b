#include "components/Blocks/Sources/Ramp.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::blocks {

Ramp::Ramp() {
  height = parameter("height", "", 1.0, "Height of ramps");
  duration = parameter("duration", "s", 2.0, "Duration of ramp (= 0.0 gives a Step)");
}

void Ramp::equations(model::Equations& eq) const {
  using symbolic::Expr;
  Expr t = Expr::time();
  Expr rising =
      if_then_else(less(t, startTime + duration), (t - startTime) * height / duration, height);
  eq.add(y == offset + if_then_else(less(t, startTime), 0.0, rising));
}

CAUSEWAY_COMPONENT(Ramp, "Blocks.Sources.Ramp",
                   "Generate a ramp signal from offset to offset + height over duration");

}  // namespace causeway::components::blocks
