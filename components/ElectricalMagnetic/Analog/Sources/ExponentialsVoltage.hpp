#pragma once
// ElectricalMagnetic.Analog.Sources.ExponentialsVoltage: rising and falling exponential voltage
// source (MSL 4.0).
//   connectors  p, n (Pin)
//   parameters  vMax          [V] = 1               upper bound for the rising edge
//               riseTime      [s] = 0.5             rise time
//               riseTimeConst [s] = 0.1             rise time constant (> 0)
//               fallTimeConst [s] = riseTimeConst   fall time constant (> 0)
//               offset        [V] = 0               voltage offset
//               startTime     [s] = 0               time the rise starts
//   variables   v [V], i [A] (OnePort)
//   equations   OnePort, and, with T = time - startTime,
//               v = offset + (if T < 0 then 0
//                             else if T < riseTime then vMax*(1 - exp(-T/riseTimeConst))
//                             else y_riseTime*exp(-(T - riseTime)/fallTimeConst))
//               y_riseTime = vMax*(1 - exp(-riseTime/riseTimeConst))
#include "components/ElectricalMagnetic/Analog/Sources/waveform_sources.hpp"

namespace causeway::components::electrical {

class ExponentialsVoltage : public ExponentialsSource {
 public:
  ExponentialsVoltage() : ExponentialsSource(SourceForm::Voltage) {}
};

}  // namespace causeway::components::electrical
