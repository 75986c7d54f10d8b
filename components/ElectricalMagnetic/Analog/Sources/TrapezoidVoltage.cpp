#include "components/ElectricalMagnetic/Analog/Sources/TrapezoidVoltage.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

TrapezoidVoltage::TrapezoidVoltage() {
  blocks::TrapezoidParameters p;
  p.amplitude = parameter("V", "V", 1.0, "Amplitude of trapezoid");
  p.rising = parameter("rising", "s", 0.0, "Rising duration of trapezoid");
  p.width = parameter("width", "s", 0.5, "Width duration of trapezoid");
  p.falling = parameter("falling", "s", 0.0, "Falling duration of trapezoid");
  p.period = parameter("period", "s", 1.0, "Time for one period");
  p.nperiod =
      integer_parameter("nperiod", -1, "Number of periods (< 0 means infinite number of periods)");
  p.offset = parameter("offset", "V", 0.0, "Voltage offset");
  p.startTime = parameter("startTime", "s", 0.0, "Time offset");
  waveform = blocks::declare_trapezoid(*this, p);
}

void TrapezoidVoltage::equations(model::Equations& eq) const {
  OnePort::equations(eq);
  eq.add(v == blocks::trapezoid_equations(eq, waveform));
}

CAUSEWAY_COMPONENT(TrapezoidVoltage, "ElectricalMagnetic.Analog.Sources.TrapezoidVoltage",
                   "Trapezoidal voltage source: offset + V*trapezoid(rising, width, falling) each "
                   "period from startTime on, nperiod times");

}  // namespace causeway::components::electrical
