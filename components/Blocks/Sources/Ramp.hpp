#pragma once
// Blocks.Sources.Ramp: generate a ramp signal (MSL 4.0).
//   connectors  y (RealOutput)
//   parameters  height        = 1   height of the ramp
//               duration  [s] = 2   duration of the ramp (> 0 here; MSL's 0 gives a step)
//               offset        = 0   offset of the output signal y
//               startTime [s] = 0   output y = offset for time < startTime
//   equations   y = offset + (if time < startTime then 0
//                             else if time < startTime + duration
//                             then (time - startTime)*height/duration
//                             else height)
#include "domains/blocks/SignalSource.hpp"

namespace causeway::components::blocks {

class Ramp : public domains::blocks::SignalSource {
 public:
  Ramp();
  void equations(model::Equations& eq) const override;

 private:
  model::Expr height, duration;
};

}  // namespace causeway::components::blocks
