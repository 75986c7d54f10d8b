#pragma once
// Blocks.Sources.ExpSine: generate an exponentially damped sine signal (MSL 4.0).
//   connectors  y (RealOutput)
//   parameters  amplitude         = 1   amplitude of the sine wave
//               f         [Hz]    = 2   frequency of the sine wave
//               phase     [rad]   = 0   phase of the sine wave
//               damping   [1/s]   = 1   damping coefficient of the sine wave
//               offset            = 0   offset of the output signal y
//               startTime [s]     = 0   output y = offset for time < startTime
//   equations   y = offset + (if time < startTime then 0
//                             else amplitude*exp(-(time - startTime)*damping)
//                                  *sin(2*pi*f*(time - startTime) + phase))
#include "domains/blocks/SignalSource.hpp"

namespace causeway::components::blocks {

class ExpSine : public domains::blocks::SignalSource {
 public:
  ExpSine();
  void equations(model::Equations& eq) const override;

 private:
  model::Expr amplitude, f, phase, damping;
};

}  // namespace causeway::components::blocks
