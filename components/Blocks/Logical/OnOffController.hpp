#pragma once
// Blocks.Logical.OnOffController: on-off controller (MSL 4.0).
//   connectors  reference, u (RealInput), y (BooleanOutput)
//   parameters  bandwidth = 0.1      bandwidth around reference signal
//               pre_y_start = false  value of pre(y) at initial time
//   equations   y = pre(y) and (u < reference + bandwidth/2)
//                   or (u < reference - bandwidth/2)
#include "core/model/component.hpp"

namespace causeway::components::blocks {

class OnOffController : public model::Component {
 public:
  OnOffController();
  void equations(model::Equations& eq) const override;

 private:
  model::Expr reference, u, y, bandwidth, pre_y_start;
};

}  // namespace causeway::components::blocks
