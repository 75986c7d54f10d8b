#pragma once
// The signal shapes shared by the Blocks.Sources blocks and the electrical
// sources built on them (MSL 4.0 drives StepVoltage with Blocks.Sources.Step,
// SineVoltage with Blocks.Sources.Sine). Each is `offset` before `startTime`.
#include <numbers>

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

}  // namespace causeway::components::blocks
