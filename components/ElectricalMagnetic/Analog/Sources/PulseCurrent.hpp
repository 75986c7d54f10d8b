#pragma once
// ElectricalMagnetic.Analog.Sources.PulseCurrent: pulse current source (MSL 4.0).
//   connectors  p, n (Pin)
//   parameters  I         [A] = 1    amplitude of the pulse
//               width         = 50   width of the pulse in % of period (0 < width < 100)
//               period    [s] = 1    time for one period
//               nperiod       = -1   number of periods (< 0 means infinite; as PulseVoltage)
//               offset    [A] = 0    current offset
//               startTime [s] = 0    time of the first rising edge
//   variables   v [V], i [A] (OnePort); count (Integer, periods begun); high (Boolean)
//   equations   OnePort, and
//               when sample(startTime, period) then count = pre(count) + 1; high = true
//               elsewhen sample(startTime + width/100*period, period) then high = false
//               i = offset + (if high and (nperiod < 0 or count <= nperiod) then I else 0)
// Both edges are sample() instants, so they are time events hit exactly
// (MSL's Blocks.Sources.Pulse gets the same instants from its integer(...) when).
#include "components/ElectricalMagnetic/Analog/Sources/waveform_sources.hpp"

namespace causeway::components::electrical {

class PulseCurrent : public PulseSource {
 public:
  PulseCurrent() : PulseSource(SourceForm::Current) {}
};

}  // namespace causeway::components::electrical
