#pragma once
// Blocks.Nonlinear.DeadZone: provide a region of zero output (MSL 4.0).
//   connectors  u (RealInput), y (RealOutput)
//   parameters  uMax = 1       upper limit of the dead zone
//               uMin = -uMax   lower limit of the dead zone
//   equations   y = smooth(0, if u > uMax then u - uMax
//                             else if u < uMin then u - uMin else 0)
// MSL wraps the shape in homotopy(actual, simplified = u); initialization
// here is a plain Newton solve, so only the actual shape is used.
#include "domains/blocks/SISO.hpp"

namespace causeway::components::blocks {

class DeadZone : public domains::blocks::SISO {
 public:
  DeadZone();
  void equations(model::Equations& eq) const override;

 private:
  model::Expr uMax, uMin;
};

}  // namespace causeway::components::blocks
