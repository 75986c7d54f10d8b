#pragma once
// The signal shapes shared by the Blocks.Sources blocks and the electrical
// sources built on them (MSL 4.0 drives StepVoltage with Blocks.Sources.Step,
// SineVoltage with Blocks.Sources.Sine, TrapezoidVoltage with
// Blocks.Sources.Trapezoid, ...): each formula is stated here once. Each is
// `offset` before `startTime`.
#include <numbers>

#include "core/model/component.hpp"
#include "core/symbolic/expr.hpp"

namespace causeway::components::blocks {

// offset + (if time < startTime then 0 else height)
inline symbolic::Expr step_waveform(const symbolic::Expr& height, const symbolic::Expr& offset,
                                    const symbolic::Expr& startTime) {
  using symbolic::Expr;
  return offset + if_then_else(less(Expr::time(), startTime), 0.0, height);
}

// offset + (if time < startTime then 0
//           else amplitude*sin(2*pi*f*(time - startTime) + phase))
inline symbolic::Expr sine_waveform(const symbolic::Expr& amplitude, const symbolic::Expr& f,
                                    const symbolic::Expr& phase, const symbolic::Expr& offset,
                                    const symbolic::Expr& startTime) {
  using symbolic::Expr;
  Expr wave = amplitude * sin(2.0 * std::numbers::pi * f * (Expr::time() - startTime) + phase);
  return offset + if_then_else(less(Expr::time(), startTime), 0.0, wave);
}

// offset + (if time < startTime then 0
//           else if time < startTime + duration then (time - startTime)*height/duration
//           else height)
inline symbolic::Expr ramp_waveform(const symbolic::Expr& height, const symbolic::Expr& duration,
                                    const symbolic::Expr& offset,
                                    const symbolic::Expr& startTime) {
  using symbolic::Expr;
  const Expr t = Expr::time();
  const Expr rising =
      if_then_else(less(t, startTime + duration), (t - startTime) * height / duration, height);
  return offset + if_then_else(less(t, startTime), 0.0, rising);
}

// offset + (if time < startTime then 0
//           else amplitude*cos(2*pi*f*(time - startTime) + phase))
inline symbolic::Expr cosine_waveform(const symbolic::Expr& amplitude, const symbolic::Expr& f,
                                      const symbolic::Expr& phase, const symbolic::Expr& offset,
                                      const symbolic::Expr& startTime) {
  using symbolic::Expr;
  const Expr t = Expr::time();
  const Expr wave = amplitude * cos(2.0 * std::numbers::pi * f * (t - startTime) + phase);
  return offset + if_then_else(less(t, startTime), 0.0, wave);
}

// offset + (if time < startTime then 0
//           else amplitude*exp(-(time - startTime)*damping)
//                *sin(2*pi*f*(time - startTime) + phase))
inline symbolic::Expr expsine_waveform(const symbolic::Expr& amplitude, const symbolic::Expr& f,
                                       const symbolic::Expr& phase, const symbolic::Expr& damping,
                                       const symbolic::Expr& offset,
                                       const symbolic::Expr& startTime) {
  using symbolic::Expr;
  const Expr t = Expr::time();
  const Expr elapsed = t - startTime;
  const Expr wave =
      amplitude * exp(-elapsed * damping) * sin(2.0 * std::numbers::pi * f * elapsed + phase);
  return offset + if_then_else(less(t, startTime), 0.0, wave);
}

// Blocks.Sources.Exponentials, T = time - startTime:
//   offset + (if T < 0 then 0
//             else if T < riseTime then outMax*(1 - exp(-T/riseTimeConst))
//             else y_riseTime*exp(-(T - riseTime)/fallTimeConst)),
//   y_riseTime = outMax*(1 - exp(-riseTime/riseTimeConst)).
inline symbolic::Expr exponentials_waveform(const symbolic::Expr& outMax,
                                            const symbolic::Expr& riseTime,
                                            const symbolic::Expr& riseTimeConst,
                                            const symbolic::Expr& fallTimeConst,
                                            const symbolic::Expr& offset,
                                            const symbolic::Expr& startTime) {
  using symbolic::Expr;
  const Expr t = Expr::time();
  const Expr y_riseTime = outMax * (1.0 - exp(-riseTime / riseTimeConst));
  const Expr rising = outMax * (1.0 - exp(-(t - startTime) / riseTimeConst));
  const Expr falling = y_riseTime * exp(-(t - startTime - riseTime) / fallTimeConst);
  return offset + if_then_else(less(t, startTime), 0.0,
                               if_then_else(less(t, startTime + riseTime), rising, falling));
}

// Blocks.Sources.Trapezoid's parameters (TrapezoidVoltage passes V as amplitude).
struct TrapezoidParameters {
  symbolic::Expr amplitude, rising, width, falling, period, nperiod, offset, startTime;
};

// The discrete state of a trapezoid, declared on its source by declare_trapezoid:
//   T_start        start time of the current period (MSL)
//   count          period count: 0 in the first period, -1 before startTime (MSL)
//   count_high, count_falling, count_low
//                  the period in which the high phase, the falling phase and the
//                  low phase last began (-1 before their first instant)
struct TrapezoidWaveform {
  TrapezoidParameters parameters;
  symbolic::Expr T_start, count, count_high, count_falling, count_low;
};

TrapezoidWaveform declare_trapezoid(model::Component& source,
                                    const TrapezoidParameters& parameters);

// Adds the when clauses of the four edges and returns the waveform: MSL's
//   offset + (if time < startTime or nperiod == 0 or (nperiod > 0 and count >= nperiod)
//               then 0
//             else if time < T_start + T_rising then amplitude*(time - T_start)/rising
//             else if time < T_start + T_width then amplitude
//             else if time < T_start + T_falling
//               then amplitude*(T_start + T_falling - time)/falling
//             else 0)
// with T_rising = rising, T_width = T_rising + width, T_falling = T_width + falling.
// Each edge is a sample(startTime + T_edge, period) clock, so every edge is a
// time event, hit exactly, where MSL's time < T_start + ... would be a state
// event on the discrete T_start. A clock counts its instants; a phase is on
// while its count equals the period count, which orders edges that fall on
// the same instant (rising = 0; T_falling = period) and ignores phases that
// begin only after the next period has (T_falling > period: MSL cuts the
// falling edge off there too).
symbolic::Expr trapezoid_equations(model::Equations& eq, const TrapezoidWaveform& waveform);

}  // namespace causeway::components::blocks
