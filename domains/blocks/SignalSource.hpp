#pragma once
// Blocks.Interfaces.SignalSource: base of the sources that start at
// `startTime` from a constant `offset` (MSL 4.0).
//   connectors  y (RealOutput)
//   parameters  offset        = 0   offset of the output signal y
//               startTime [s] = 0   output y = offset for time < startTime
#include "domains/blocks/SISO.hpp"

namespace causeway::domains::blocks {

class SignalSource : public SO {
 public:
  SignalSource() {
    offset = parameter("offset", "", 0.0, "Offset of output signal y");
    startTime = parameter("startTime", "s", 0.0, "Output y = offset for time < startTime");
  }

 protected:
  model::Expr offset, startTime;
};

}  // namespace causeway::domains::blocks
