#pragma once
// Blocks.Logical.Switch: switch between two Real signals (MSL 4.0).
//   connectors  u1 (RealInput), u2 (BooleanInput), u3 (RealInput), y (RealOutput)
//   equations   y = if u2 then u1 else u3
#include "core/model/component.hpp"
#include "domains/blocks/BooleanSignal.hpp"
#include "domains/blocks/RealSignal.hpp"

namespace causeway::components::blocks {

class Switch : public model::Component {
 public:
  Switch()
      : u1(connector<domains::blocks::RealInput>("u1").value),
        u2(connector<domains::blocks::BooleanInput>("u2").value),
        u3(connector<domains::blocks::RealInput>("u3").value),
        y(connector<domains::blocks::RealOutput>("y").value) {}
  void equations(model::Equations& eq) const override { eq.add(y == if_then_else(u2, u1, u3)); }

 private:
  model::Expr u1, u2, u3, y;
};

}  // namespace causeway::components::blocks
