#pragma once
// Blocks.Sources.Sine: generate a sine signal (MSL 4.0).
//   connectors  y (RealOutput)
//   parameters  amplitude       = 1   amplitude of the sine wave
//               f         [Hz]  = 1   frequency
//               phase     [rad] = 0   phase
//               offset          = 0   offset of the output signal y
//               startTime [s]   = 0   output y = offset for time < startTime
//   equations   y = offset + (if time < startTime then 0
//                             else amplitude*sin(2*pi*f*(time - startTime) + phase))
#include "domains/blocks/SISO.hpp"

namespace causeway::components::blocks {

class Sine : public domains::blocks::SO {
 public:
  Sine();
  void equations(model::Equations& eq) const override;

 private:
  model::Expr amplitude, f, phase, offset, startTime;
};

}  // namespace causeway::components::blocks
