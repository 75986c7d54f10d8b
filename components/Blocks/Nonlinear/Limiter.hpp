#pragma once
// Blocks.Nonlinear.Limiter: limit the range of a signal (MSL 4.0).
//   connectors  u (RealInput), y (RealOutput)
//   parameters  uMax   = 1       upper limit of the input signal
//               uMin   = -uMax   lower limit of the input signal
//               strict = false   true: limits with noEvent(..)
//   equations   y = smooth(0, if u > uMax then uMax else if u < uMin then uMin else u)
// MSL's homotopyType (the simplified expression for homotopy-based
// initialization) is not offered: initialization here is a plain Newton solve.
#include "domains/blocks/SISO.hpp"

namespace causeway::components::blocks {

class Limiter : public domains::blocks::SISO {
 public:
  Limiter();
  void equations(model::Equations& eq) const override;

 private:
  model::Expr uMax, uMin, strict;
};

}  // namespace causeway::components::blocks
