#pragma once
// Blocks.Math.Abs: output the absolute value of the input (MSL 4.0).
//   connectors     u (RealInput), y (RealOutput)
//   parameters     generateEvent = false   choose whether events shall be generated
//   equations      y = if generateEvent then (if u >= 0 then u else -u)
//                      else noEvent(if u >= 0 then u else -u)
#include "domains/blocks/SISO.hpp"

namespace causeway::components::blocks {

class Abs : public domains::blocks::SISO {
 public:
  Abs() {
    generateEvent =
        boolean_parameter("generateEvent", false, "Choose whether events shall be generated");
  }
  void equations(model::Equations& eq) const override {
    model::Expr magnitude = if_then_else(greater_equal(u, 0.0), u, -u);
    eq.add(y == if_then_else(generateEvent, magnitude, no_event(magnitude)));
  }

 private:
  model::Expr generateEvent;
};

}  // namespace causeway::components::blocks
