#include "components/Blocks/Sources/Trapezoid.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::blocks {

Trapezoid::Trapezoid() {
  TrapezoidParameters p;
  p.amplitude = parameter("amplitude", "", 1.0, "Amplitude of trapezoid");
  p.rising = parameter("rising", "s", 0.0, "Rising duration of trapezoid");
  p.width = parameter("width", "s", 0.5, "Width duration of trapezoid");
  p.falling = parameter("falling", "s", 0.0, "Falling duration of trapezoid");
  p.period = parameter("period", "s", 1.0, "Time for one period");
  p.nperiod =
      integer_parameter("nperiod", -1, "Number of periods (< 0 means infinite number of periods)");
  p.offset = parameter("offset", "", 0.0, "Offset of output signal");
  p.startTime = parameter("startTime", "s", 0.0, "Output = offset for time < startTime");
  waveform = declare_trapezoid(*this, p);
}

void Trapezoid::equations(model::Equations& eq) const {
  eq.add(y == trapezoid_equations(eq, waveform));
}

CAUSEWAY_COMPONENT(Trapezoid, "Blocks.Sources.Trapezoid",
                   "Generate trapezoidal signal of type Real: rises to amplitude in rising, holds "
                   "it for width, falls in falling, each period from startTime on, nperiod times");

}  // namespace causeway::components::blocks
