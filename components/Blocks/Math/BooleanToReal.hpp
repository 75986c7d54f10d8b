#pragma once
// Blocks.Math.BooleanToReal: convert Boolean to Real signal (MSL 4.0).
//   connectors  u (BooleanInput), y (RealOutput)
//   parameters  realTrue = 1    output signal for true input
//               realFalse = 0   output signal for false input
//   equations   y = if u then realTrue else realFalse
#include "core/model/component.hpp"
#include "domains/blocks/BooleanSignal.hpp"
#include "domains/blocks/RealSignal.hpp"

namespace causeway::components::blocks {

class BooleanToReal : public model::Component {
 public:
  BooleanToReal()
      : u(connector<domains::blocks::BooleanInput>("u").value),
        y(connector<domains::blocks::RealOutput>("y").value) {
    realTrue = parameter("realTrue", "", 1.0, "Output signal for true input");
    realFalse = parameter("realFalse", "", 0.0, "Output signal for false input");
  }
  void equations(model::Equations& eq) const override {
    eq.add(y == if_then_else(u, realTrue, realFalse));
  }

 private:
  model::Expr u, y, realTrue, realFalse;
};

}  // namespace causeway::components::blocks
