#pragma once
// ElectricalMagnetic.Analog.Sources.ExponentialsCurrent: rising and falling exponential current
// source (MSL 4.0).
//   connectors  p, n (Pin)
//   parameters  iMax          [A] = 1               upper bound for the rising edge
//               riseTime      [s] = 0.5             rise time
//               riseTimeConst [s] = 0.1             rise time constant (> 0)
//               fallTimeConst [s] = riseTimeConst   fall time constant (> 0)
//               offset        [A] = 0               current offset
//               startTime     [s] = 0               time the rise starts
//   variables   v [V], i [A] (OnePort)
//   equations   OnePort, and, with T = time - startTime,
//               i = offset + (if T < 0 then 0
//                             else if T < riseTime then iMax*(1 - exp(-T/riseTimeConst))
//                             else y_riseTime*exp(-(T - riseTime)/fallTimeConst))
//               y_riseTime = iMax*(1 - exp(-riseTime/riseTimeConst))
#include "components/ElectricalMagnetic/Analog/Sources/waveform_sources.hpp"

namespace causeway::components::electrical {

class ExponentialsCurrent : public ExponentialsSource {
 public:
  ExponentialsCurrent() : ExponentialsSource(SourceForm::Current) {}
};

}  // namespace causeway::components::electrical
