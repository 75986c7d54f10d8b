#pragma once
// Blocks.Sources.Step: generate a step signal (MSL 4.0).
//   connectors  y (RealOutput)
//   parameters  height        = 1   height of the step
//               offset        = 0   offset of the output signal y
//               startTime [s] = 0   output y = offset for time < startTime
//   equations   y = offset + (if time < startTime then 0 else height)
#include "domains/blocks/SISO.hpp"

namespace causeway::components::blocks {

class Step : public domains::blocks::SO {
 public:
  Step();
  void equations(model::Equations& eq) const override;

 private:
  model::Expr height, offset, startTime;
};

}  // namespace causeway::components::blocks
