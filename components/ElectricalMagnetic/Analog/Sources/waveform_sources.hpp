#pragma once
// The halves the voltage and the current form of each waveform source share.
// MSL 4.0 builds XVoltage on Interfaces.VoltageSource (v = signalSource.y) and
// XCurrent on Interfaces.CurrentSource (i = signalSource.y), each a OnePort
// with `offset` and `startTime` whose signalSource is a Blocks.Sources block.
// Here one class per waveform declares its parameters for either form (the
// amplitude is V [V] or I [A]) and states the waveform once; XVoltage and
// XCurrent only pick the form. Parameters are declared in MSL's order: the
// waveform's own, then offset and startTime (MSL's extends comes after them).
#include <string>

#include "components/Blocks/Sources/waveforms.hpp"
#include "domains/electrical/OnePort.hpp"

namespace causeway::components::electrical {

enum class SourceForm { Voltage, Current };

// Interfaces.VoltageSource / Interfaces.CurrentSource.
class WaveformSource : public domains::electrical::OnePort {
 protected:
  explicit WaveformSource(SourceForm form) : form_(form) {}

  // "V" for a voltage source, "A" for a current source.
  const char* unit() const { return form_ == SourceForm::Voltage ? "V" : "A"; }
  // The amplitude: V [V] of a voltage source, I [A] of a current source.
  model::Expr amplitude_parameter(double default_value, const std::string& description);
  // offset [V or A] = 0 and startTime [s] = 0.
  void declare_offset_and_startTime();
  // OnePort's equations and v = waveform (i = waveform for a current source).
  void source_equations(model::Equations& eq, const model::Expr& waveform) const;

  SourceForm form_;
  model::Expr offset, startTime;
};

// Blocks.Sources.Step: offset + (if time < startTime then 0 else V).
class StepSource : public WaveformSource {
 public:
  void equations(model::Equations& eq) const override;

 protected:
  explicit StepSource(SourceForm form);
  model::Expr height;
};

// Blocks.Sources.Ramp: offset + (if time < startTime then 0
//   else if time < startTime + duration then (time - startTime)*V/duration else V).
class RampSource : public WaveformSource {
 public:
  void equations(model::Equations& eq) const override;

 protected:
  explicit RampSource(SourceForm form);
  model::Expr height, duration;
};

// Blocks.Sources.Sine: offset + (if time < startTime then 0
//   else V*sin(2*pi*f*(time - startTime) + phase)).
class SineSource : public WaveformSource {
 public:
  void equations(model::Equations& eq) const override;

 protected:
  explicit SineSource(SourceForm form);
  model::Expr amplitude, f, phase;
};

// Blocks.Sources.Cosine: offset + (if time < startTime then 0
//   else V*cos(2*pi*f*(time - startTime) + phase)).
class CosineSource : public WaveformSource {
 public:
  void equations(model::Equations& eq) const override;

 protected:
  explicit CosineSource(SourceForm form);
  model::Expr amplitude, phase, f;
};

// Blocks.Sources.ExpSine: offset + (if time < startTime then 0
//   else V*exp(-(time - startTime)*damping)*sin(2*pi*f*(time - startTime) + phase)).
class ExpSineSource : public WaveformSource {
 public:
  void equations(model::Equations& eq) const override;

 protected:
  explicit ExpSineSource(SourceForm form);
  model::Expr amplitude, f, phase, damping;
};

// Blocks.Sources.Exponentials with outMax = vMax (iMax), T = time - startTime:
//   offset + (if T < 0 then 0
//             else if T < riseTime then vMax*(1 - exp(-T/riseTimeConst))
//             else y_riseTime*exp(-(T - riseTime)/fallTimeConst)),
//   y_riseTime = vMax*(1 - exp(-riseTime/riseTimeConst)).
class ExponentialsSource : public WaveformSource {
 public:
  void equations(model::Equations& eq) const override;

 protected:
  explicit ExponentialsSource(SourceForm form);
  model::Expr outMax, riseTime, riseTimeConst, fallTimeConst;
};

// Blocks.Sources.SawTooth (nperiod = -1, as MSL's SawToothVoltage leaves it):
//   when sample(startTime, period) then T_start = time
//   offset + (if time < startTime then 0 else V*(time - T_start)/period)
// The falling edges are sample() instants: time events hit exactly, where
// MSL's `when integer((time - startTime)/period) > pre(count)` would be a
// state event on a discontinuous function. T_start starts at startTime: valid
// for startTime > (experiment start) - period.
class SawToothSource : public WaveformSource {
 public:
  void equations(model::Equations& eq) const override;

 protected:
  explicit SawToothSource(SourceForm form);
  model::Expr amplitude, period, T_start;
};

// Blocks.Sources.Pulse, its edges as sample() clocks (time events hit exactly):
//   when sample(startTime, period) then count = pre(count) + 1; high = true
//   elsewhen sample(startTime + width/100*period, period) then high = false
//   offset + (if high and (nperiod < 0 or count <= nperiod) then V else 0)
class PulseSource : public WaveformSource {
 public:
  void equations(model::Equations& eq) const override;

 protected:
  explicit PulseSource(SourceForm form);
  model::Expr amplitude, width, period, nperiod, count, high;
};

// Blocks.Sources.Trapezoid (waveforms.hpp: every edge a time event).
class TrapezoidSource : public WaveformSource {
 public:
  void equations(model::Equations& eq) const override;

 protected:
  explicit TrapezoidSource(SourceForm form);
  blocks::TrapezoidWaveform waveform;
};

}  // namespace causeway::components::electrical
