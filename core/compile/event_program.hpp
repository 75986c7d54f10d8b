#pragma once
// The discrete part of a model compiled for the event loop (Modelica 8.6):
// zero-crossing functions of the relations, time events of sample() and of
// relations on time alone, and the event iteration — discrete equations and
// when clauses evaluated until the discrete values no longer change, pre()
// updated between rounds, reinit applied to states.
#include <limits>
#include <string>
#include <vector>

#include "core/analysis/dae_form.hpp"
#include "core/compile/delay_lines.hpp"
#include "core/compile/input_layout.hpp"
#include "core/compile/table_clock.hpp"
#include "core/compile/tape.hpp"
#include "core/solve/uniform_times.hpp"

namespace causeway::compile {

class EventProgram {
 public:
  explicit EventProgram(const analysis::DaeForm& form);

  bool empty() const { return form_.hybrid.empty(); }
  // Current values of the discrete symbols, in HybridSystem::discrete_symbols order.
  const std::vector<double>& values() const { return values_; }

  // The conditions located by root finding, plus one that never crosses when
  // the model has delay(): IDA evaluates roots after every accepted step,
  // which is where the delay history is recorded.
  int root_count() const { return static_cast<int>(root_conditions_.size()) + (delays_.empty() ? 0 : 1); }
  void roots(double t, const double* y, const double* yp, double* g);
  std::string root_name(int k) const;
  double next_time_event(double t) const;

  // delay(): the history starts at the consistent initial values; the
  // residual reads e(t - T) through delayed_values() into its memory.
  bool has_delays() const { return !delays_.empty(); }
  double shortest_delay() const { return delays_.shortest_delay(); }
  void start_delay_history(double t, const double* y, const double* yp);
  // Writes the delayed values at t into a tape memory of this layout.
  void write_delayed_values(double t, double* memory) const;

  // Discrete values at the start (initial() true): start values, relations
  // from (y, yp), when clauses with initial() fire.
  void initialize(double t, double* y, const double* yp);
  // The event iteration at t; `roots_found` from the root finder or nullptr.
  void handle_event(double t, double* y, const double* yp, const int* roots_found);
  // Whether a relation's value now differs from its clear sign at (t, y, yp).
  bool relations_changed(double t, const double* y, const double* yp);
  std::string changed_relation() const;

  static constexpr int kMaxIterations = 50;

 private:
  void run(const Tape& tape, std::vector<double>& memory, double t, const double* y,
           const double* yp) const;
  void update_conditions(double t, const double* y, const double* yp, const int* roots_found,
                         bool discrete_only);
  bool iterate(double t, double* y, const double* yp);
  bool sample_instant(std::size_t sample, double t) const;
  double relation_value(std::size_t condition, double g) const;
  std::string describe_condition(int condition) const;
  // g just after t along the current trajectory (y + delta*y'): decides
  // relations whose g is zero at the event itself.
  void extrapolated_g(double t, const double* y, const double* yp, std::vector<double>& g);
  void settle_when_memory(double t, const double* y, const double* yp);

  const analysis::DaeForm& form_;
  InputLayout layout_;
  std::vector<double> values_;

  // Offsets of each kind in values_.
  std::size_t sample_offset_ = 0, variable_offset_ = 0, pre_offset_ = 0;

  Tape g_tape_;  // g_k = lhs - rhs for every condition
  std::vector<double> g_memory_;
  std::vector<double> g_;
  std::vector<bool> continuous_condition_;  // g depends on y, y' or time
  std::vector<int> root_conditions_;        // conditions located by root finding
  std::vector<std::pair<std::size_t, double>> time_conditions_;  // condition, the time it changes
  std::vector<solve::UniformTimes> sample_times_;  // start + k*period, from k (solve/uniform_times.hpp)
  DelayLines delays_;               // the histories of delay()
  std::vector<double> delay_memory_;
  std::size_t delay_offset_ = 0;     // their values in values_
  bool record_right_limit_ = false;  // the next recorded point follows an event
  TableClock tables_;            // the breakpoints of tables over time
  std::size_t segment_offset_ = 0;  // their held segments in values_

  // One tape for everything evaluated in a round: discrete equations, when
  // conditions, assignments, reinit values, continuous values pre() needs.
  Tape round_tape_;
  std::vector<double> round_memory_;
  std::size_t equations_at_ = 0;
  std::vector<std::size_t> equation_target_;  // value index each discrete equation assigns
  struct BranchOutputs {
    std::size_t condition = 0;
    std::vector<std::pair<std::size_t, std::size_t>> assignments;  // value index, output
    std::vector<std::pair<int, std::size_t>> reinits;              // slot (negative: -slot-1 with sign -1), output
    std::vector<double> reinit_sign;
  };
  std::vector<std::vector<BranchOutputs>> whens_;
  std::vector<std::vector<bool>> when_memory_;  // each branch condition's value before this event
  std::vector<std::pair<std::size_t, std::size_t>> continuous_pre_;  // pre index, output
  std::vector<std::pair<std::size_t, std::size_t>> discrete_pre_;    // pre index, value index
  std::vector<double> round_outputs_;
  int last_changed_ = -1;  // condition index, for messages
  // The event iteration, one pre() round per call of handle_event.
  bool one_round_ = false;
  bool pending_round_ = false;  // pre() changed: the event needs another round
  double event_time_ = std::numeric_limits<double>::quiet_NaN();
  int rounds_at_event_ = 0;
};

}  // namespace causeway::compile
