#include "components/ElectricalMagnetic/Analog/Sources/waveform_sources.hpp"

#include "components/ElectricalMagnetic/Analog/Ideal/ideal_curve.hpp"

namespace causeway::components::electrical {

using symbolic::Expr;
using symbolic::Op;

namespace {

Expr sample(const Expr& start, const Expr& interval) {
  return Expr::create(Op::Sample, {start, interval});
}

}  // namespace

model::Expr WaveformSource::amplitude_parameter(double default_value,
                                                const std::string& description) {
  return parameter(form_ == SourceForm::Voltage ? "V" : "I", unit(), default_value, description);
}

void WaveformSource::declare_offset_and_startTime() {
  offset = parameter("offset", unit(), 0.0,
                     form_ == SourceForm::Voltage ? "Voltage offset" : "Current offset");
  startTime = parameter("startTime", "s", 0.0, "Time offset");
}

void WaveformSource::source_equations(model::Equations& eq, const model::Expr& waveform) const {
  OnePort::equations(eq);
  eq.add((form_ == SourceForm::Voltage ? v : i) == waveform);
}

StepSource::StepSource(SourceForm form) : WaveformSource(form) {
  height = amplitude_parameter(1.0, "Height of step");
  declare_offset_and_startTime();
}

void StepSource::equations(model::Equations& eq) const {
  source_equations(eq, blocks::step_waveform(height, offset, startTime));
}

RampSource::RampSource(SourceForm form) : WaveformSource(form) {
  height = amplitude_parameter(1.0, "Height of ramp");
  duration = parameter("duration", "s", 2.0, "Duration of ramp");
  declare_offset_and_startTime();
}

void RampSource::equations(model::Equations& eq) const {
  source_equations(eq, blocks::ramp_waveform(height, duration, offset, startTime));
}

SineSource::SineSource(SourceForm form) : WaveformSource(form) {
  amplitude = amplitude_parameter(1.0, "Amplitude of sine wave");
  f = parameter("f", "Hz", 1.0, "Frequency of sine wave");
  phase = parameter("phase", "rad", 0.0, "Phase of sine wave");
  declare_offset_and_startTime();
}

void SineSource::equations(model::Equations& eq) const {
  source_equations(eq, blocks::sine_waveform(amplitude, f, phase, offset, startTime));
}

CosineSource::CosineSource(SourceForm form) : WaveformSource(form) {
  amplitude = amplitude_parameter(1.0, "Amplitude of cosine wave");
  phase = parameter("phase", "rad", 0.0, "Phase of cosine wave");
  f = parameter("f", "Hz", 1.0, "Frequency of cosine wave");
  declare_offset_and_startTime();
}

void CosineSource::equations(model::Equations& eq) const {
  source_equations(eq, blocks::cosine_waveform(amplitude, f, phase, offset, startTime));
}

ExpSineSource::ExpSineSource(SourceForm form) : WaveformSource(form) {
  amplitude = amplitude_parameter(1.0, "Amplitude of sine wave");
  f = parameter("f", "Hz", 2.0, "Frequency of sine wave");
  phase = parameter("phase", "rad", 0.0, "Phase of sine wave");
  damping = parameter("damping", "1/s", 1.0, "Damping coefficient of sine wave");
  declare_offset_and_startTime();
}

void ExpSineSource::equations(model::Equations& eq) const {
  source_equations(eq,
                   blocks::expsine_waveform(amplitude, f, phase, damping, offset, startTime));
}

ExponentialsSource::ExponentialsSource(SourceForm form) : WaveformSource(form) {
  outMax = parameter(form == SourceForm::Voltage ? "vMax" : "iMax", unit(), 1.0,
                     "Upper bound for rising edge");
  riseTime = parameter("riseTime", "s", 0.5, "Rise time");
  riseTimeConst = parameter("riseTimeConst", "s", 0.1, "Rise time constant");
  fallTimeConst = add_parameter("fallTimeConst", "s", riseTimeConst, "Fall time constant").expr();
  declare_offset_and_startTime();
}

void ExponentialsSource::equations(model::Equations& eq) const {
  source_equations(eq, blocks::exponentials_waveform(outMax, riseTime, riseTimeConst,
                                                       fallTimeConst, offset, startTime));
}

SawToothSource::SawToothSource(SourceForm form) : WaveformSource(form) {
  amplitude = amplitude_parameter(1.0, "Amplitude of saw tooth");
  period = parameter("period", "s", 1.0, "Time for one period");
  declare_offset_and_startTime();
  T_start = discrete_variable("T_start", "s", {.description = "Start time of current period"});
  find_variable("T_start")->start = startTime;
}

void SawToothSource::equations(model::Equations& eq) const {
  const Expr t = Expr::time();
  eq.add_when(model::WhenClause{sample(startTime, period), {T_start == t}, {}, {}, {}, {}, {}});
  source_equations(
      eq, offset + if_then_else(less(t, startTime), 0.0, amplitude * (t - T_start) / period));
}

PulseSource::PulseSource(SourceForm form) : WaveformSource(form) {
  amplitude = amplitude_parameter(1.0, "Amplitude of pulse");
  width = parameter("width", "1", 50.0, "Width of pulse in % of period");
  period = parameter("period", "s", 1.0, "Time for one period");
  nperiod =
      integer_parameter("nperiod", -1, "Number of periods (< 0 means infinite number of periods)");
  declare_offset_and_startTime();
  count = integer_variable("count", {.start = 0.0, .description = "Number of periods begun"});
  high = boolean_variable("high", {.start = 0.0, .description = "True during the pulse"});
}

void PulseSource::equations(model::Equations& eq) const {
  const Expr rising = sample(startTime, period);
  const Expr falling = sample(startTime + width / 100.0 * period, period);
  model::WhenClause on_fall{falling, {high == 0.0, count == pre(count)}, {}, {}, {}, {}, {}};
  eq.add_when(model::WhenClause{
      rising, {high == 1.0, count == pre(count) + 1.0}, {}, {on_fall}, {}, {}, {}});
  const Expr within_nperiod = logical_or(less(nperiod, 0.0), less_equal(count, nperiod));
  source_equations(eq, offset + if_then_else(logical_and(high, within_nperiod), amplitude, 0.0));
}

TrapezoidSource::TrapezoidSource(SourceForm form) : WaveformSource(form) {
  blocks::TrapezoidParameters p;
  p.amplitude = amplitude_parameter(1.0, "Amplitude of trapezoid");
  p.rising = parameter("rising", "s", 0.0, "Rising duration of trapezoid");
  p.width = parameter("width", "s", 0.5, "Width duration of trapezoid");
  p.falling = parameter("falling", "s", 0.0, "Falling duration of trapezoid");
  p.period = parameter("period", "s", 1.0, "Time for one period");
  p.nperiod =
      integer_parameter("nperiod", -1, "Number of periods (< 0 means infinite number of periods)");
  declare_offset_and_startTime();
  p.offset = offset;
  p.startTime = startTime;
  waveform = blocks::declare_trapezoid(*this, p);
}

void TrapezoidSource::equations(model::Equations& eq) const {
  source_equations(eq, blocks::trapezoid_equations(eq, waveform));
}

}  // namespace causeway::components::electrical
