#pragma once
// delay(e, T) (events::Delay): the history of each delayed expression e,
// recorded at the solver's accepted steps, and e(t - T) read back from it.
// Before t0 + T the value is e(t0), as Modelica defines it. Between recorded
// points the history is a cubic Hermite curve where de/dt is known from the
// slots (e over states, parameters and time), linear otherwise; the solver's
// step is kept below the shortest delay so a step never reads its own future.
#include <deque>
#include <vector>

#include "core/analysis/dae_form.hpp"
#include "core/compile/input_layout.hpp"
#include "core/compile/tape.hpp"

namespace causeway::compile {

class DelayLines {
 public:
  DelayLines() = default;
  DelayLines(const analysis::DaeForm& form, const InputLayout& layout);

  bool empty() const { return lines_.empty(); }
  std::size_t size() const { return lines_.size(); }
  double shortest_delay() const;

  // Records every e at an accepted solution point; points at or before the
  // last recorded time are ignored (a root search looks back inside a step),
  // except `after_event`, which adds the right limit at the same time.
  void record(double t, const double* memory, bool after_event = false);
  // Forgets what was recorded after t (an event at t ended the step there).
  void truncate_after(double t);
  void clear() {
    for (auto& line : lines_) line.history.clear();
  }
  // The start's discontinuity (e(t0) held before t0) reappears, ever
  // smoother, at t0 + k*T: the first few of those instants after t, as time
  // events, so no step straddles a kink. +inf when none is left.
  double next_echo(double t, double margin) const;
  // e_k(t - T_k) for every line, into out[k].
  void values_at(double t, double* out) const;

  // The tape computing e_k (outputs 0..n-1) and de_k/dt (n..2n-1) over the
  // layout's memory; the caller fills the memory.
  const Tape& tape() const { return tape_; }

 private:
  struct Point {
    double t, value, slope;
  };
  struct Line {
    double delay = 0.0;
    bool has_slope = false;
    std::deque<Point> history;
    double start = 0.0;  // t0, the first recorded time
  };
  static constexpr int kEchoes = 3;
  double value_of(const Line& line, double t) const;

  Tape tape_;
  std::vector<Line> lines_;
};

}  // namespace causeway::compile
