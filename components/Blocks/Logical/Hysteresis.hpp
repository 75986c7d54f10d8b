#pragma once
// Blocks.Logical.Hysteresis: transform Real to Boolean signal with hysteresis (MSL 4.0).
//   connectors  u (RealInput), y (BooleanOutput)
//   parameters  uLow = 0             if y = true and u < uLow, switch to y = false
//               uHigh = 1            if y = false and u > uHigh, switch to y = true
//               pre_y_start = false  value of pre(y) at initial time
//   equations   y = not pre(y) and u > uHigh or pre(y) and u >= uLow
//               (state events where u = uHigh and u = uLow)
#include "core/model/component.hpp"

namespace causeway::components::blocks {

class Hysteresis : public model::Component {
 public:
  Hysteresis();
  void equations(model::Equations& eq) const override;

 private:
  model::Expr u, y, uLow, uHigh, pre_y_start;
};

}  // namespace causeway::components::blocks
