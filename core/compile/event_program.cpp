#include "core/compile/event_program.hpp"

#include <cmath>
#include <cstring>

#include "core/common/error.hpp"
#include "core/compile/output_evaluator.hpp"
#include "core/solve/solver_error.hpp"
#include "core/symbolic/analysis.hpp"
#include "core/symbolic/differentiate.hpp"
#include "core/symbolic/interpolation.hpp"

namespace causeway::compile {

using symbolic::Expr;
using symbolic::Op;
using symbolic::SymbolId;

namespace {

// A relation is decided by the sign of g only when |g| is clearly non-zero:
// at a root g is zero up to rounding, and the root's direction decides.
constexpr double kClearSign = 1e-12;

}  // namespace

EventProgram::EventProgram(const analysis::DaeForm& form) : form_(form), layout_(form) {
  const events::HybridSystem& h = form.hybrid;
  std::vector<SymbolId> symbols = h.discrete_symbols();
  values_.assign(symbols.size(), 0.0);
  sample_offset_ = h.conditions.size();
  variable_offset_ = sample_offset_ + h.samples.size();
  pre_offset_ = variable_offset_ + h.variables.size();
  symbolic::SymbolMap<std::size_t> value_index;
  for (std::size_t k = 0; k < symbols.size(); ++k) value_index[symbols[k]] = k;
  symbolic::SymbolMap<double> parameters;
  for (const auto& p : form.parameters) parameters[p.symbol] = p.value;
  auto parameter_value = [&](const Expr& e) {
    return symbolic::evaluate(e, [&](SymbolId s) {
      const double* v = parameters.find(s);
      if (!v) throw ModelError("'" + symbolic::symbol_name(s) + "' must be a parameter here");
      return *v;
    });
  };
  VariableExpressions expressions(form);
  symbolic::SymbolMap<int> slot_of;
  for (std::size_t k = 0; k < form.slots.size(); ++k) {
    slot_of[form.slots[k].symbol] = static_cast<int>(k);
    if (form.slots[k].differential) slot_of[form.slots[k].derivative] = static_cast<int>(k);
  }

  // Zero-crossing functions, and which conditions are state or time events.
  std::vector<Expr> g;
  for (std::size_t k = 0; k < h.conditions.size(); ++k) {
    const auto& c = h.conditions[k];
    Expr gk = expressions.in_slots(c.lhs - c.rhs);
    g.push_back(gk);
    bool on_slots = false, on_discrete = false;
    for (SymbolId s : symbolic::symbols_of(gk)) {
      on_slots = on_slots || slot_of.contains(s);
      on_discrete = on_discrete || value_index.contains(s);
    }
    bool on_time = symbolic::contains_op(gk, Op::Time);
    continuous_condition_.push_back(on_slots || on_time);
    if (!on_slots && !on_discrete && on_time && c.op != Op::Eq && c.op != Op::Ne) {
      // g(time) over parameters: if linear in time, the instant is known ahead.
      Expr slope = symbolic::differentiate_time(gk, [](SymbolId) { return Expr(0.0); });
      if (!symbolic::contains_op(slope, Op::Time)) {
        double rate = parameter_value(slope);
        if (rate != 0.0) {
          double at = -symbolic::evaluate(gk, [&](SymbolId s) { return *parameters.find(s); }, 0.0) / rate;
          time_conditions_.emplace_back(k, at);
          continue;
        }
      }
    }
    if (on_slots || on_time) root_conditions_.push_back(static_cast<int>(k));
  }
  g_tape_ = layout_.builder().build(g);
  g_memory_ = g_tape_.fresh_memory();
  layout_.write_parameters(form, g_memory_.data());
  g_.assign(g.size(), 0.0);

  for (const auto& s : h.samples) {
    double start = parameter_value(s.start);
    double period = parameter_value(s.period);
    if (!(period > 0)) throw ModelError("sample() needs a positive period, got " + std::to_string(period));
    sample_times_.emplace_back(start, period);
  }

  // Everything a round of the event iteration evaluates, in one tape.
  std::vector<Expr> outputs;
  equations_at_ = outputs.size();
  for (const auto& e : h.equations) outputs.push_back(expressions.in_slots(e.value));
  for (const auto& block : h.whens) {
    std::vector<BranchOutputs> branches;
    for (const auto& b : block.branches) {
      BranchOutputs out;
      out.condition = outputs.size();
      outputs.push_back(expressions.in_slots(b.condition));
      for (const auto& a : b.assignments) {
        out.assignments.emplace_back(*value_index.find(a.variable), outputs.size());
        outputs.push_back(expressions.in_slots(a.value));
      }
      for (const auto& r : b.reinits) {
        // The state is a slot, or an alias of one (x = ±slot).
        Expr target = expressions.of(r.variable);
        double sign = 1.0;
        if (target.op() == Op::Neg) {
          sign = -1.0;
          target = target.arg(0);
        }
        const int* slot = target.is_symbol() ? slot_of.find(target.symbol_id()) : nullptr;
        if (!slot || !form.slots[*slot].differential || form.slots[*slot].symbol != target.symbol_id())
          throw ModelError("reinit(" + symbolic::symbol_name(r.variable) + ", ...): '" +
                               symbolic::symbol_name(r.variable) + "' is not a state of the model",
                           b.where, b.origin);
        out.reinits.emplace_back(*slot, outputs.size());
        out.reinit_sign.push_back(sign);
        outputs.push_back(expressions.in_slots(r.value));
      }
      branches.push_back(std::move(out));
    }
    when_memory_.emplace_back(branches.size(), false);
    whens_.push_back(std::move(branches));
  }
  for (std::size_t p = 0; p < h.pre_values.size(); ++p) {
    const auto& pre = h.pre_values[p];
    if (const std::size_t* of = value_index.find(pre.of)) {
      discrete_pre_.emplace_back(pre_offset_ + p, *of);
    } else {
      continuous_pre_.emplace_back(pre_offset_ + p, outputs.size());
      outputs.push_back(expressions.of(pre.of));
    }
  }
  for (const auto& e : h.equations) equation_target_.push_back(*value_index.find(e.variable));
  round_tape_ = layout_.builder().build(outputs);
  round_memory_ = round_tape_.fresh_memory();
  layout_.write_parameters(form, round_memory_.data());
  round_outputs_.assign(outputs.size(), 0.0);

  for (std::size_t v = 0; v < h.variables.size(); ++v)
    values_[variable_offset_ + v] = parameter_value(h.variables[v].start);
  segment_offset_ = pre_offset_ + h.pre_values.size();
  tables_ = TableClock(h.table_segments, parameter_value);
  for (std::size_t k = 0; k < h.table_segments.size(); ++k)
    values_[segment_offset_ + k] = symbolic::Table1D::kSearch;  // until initialize()
  delay_offset_ = segment_offset_ + h.table_segments.size();
  delays_ = DelayLines(form, layout_);
  if (!delays_.empty()) {
    delay_memory_ = delays_.tape().fresh_memory();
    layout_.write_parameters(form, delay_memory_.data());
  }
}

void EventProgram::start_delay_history(double t, const double* y, const double* yp) {
  if (delays_.empty()) return;
  delays_.clear();
  run(delays_.tape(), delay_memory_, t, y, yp);
  delays_.record(t, delay_memory_.data());
}

void EventProgram::write_delayed_values(double t, double* memory) const {
  if (!delays_.empty()) delays_.values_at(t, memory + layout_.discrete(static_cast<std::uint32_t>(delay_offset_)));
}

void EventProgram::run(const Tape& tape, std::vector<double>& memory, double t, const double* y,
                       const double* yp) const {
  std::memcpy(memory.data() + layout_.y(0), y, layout_.slots * sizeof(double));
  std::memcpy(memory.data() + layout_.yp(0), yp, layout_.slots * sizeof(double));
  layout_.write_discretes(values_.data(), memory.data());
  write_delayed_values(t, memory.data());
  memory[layout_.time()] = t;
  tape.run(memory.data());
}

void EventProgram::roots(double t, const double* y, const double* yp, double* g) {
  run(g_tape_, g_memory_, t, y, yp);
  const auto& out = g_tape_.outputs();
  for (std::size_t k = 0; k < root_conditions_.size(); ++k) g[k] = g_memory_[out[root_conditions_[k]]];
  if (delays_.empty()) return;
  g[root_conditions_.size()] = 1.0;  // never crosses
  run(delays_.tape(), delay_memory_, t, y, yp);
  delays_.record(t, delay_memory_.data(), record_right_limit_);
  record_right_limit_ = false;
}

std::string EventProgram::root_name(int k) const {
  if (k == static_cast<int>(root_conditions_.size())) return "the history clock of delay()";
  return describe_condition(root_conditions_[k]);
}

std::string EventProgram::describe_condition(int k) const {
  const auto& c = form_.hybrid.conditions[k];
  std::string name = "the relation " + c.text;
  if (!c.origin.empty()) name += " in component '" + c.origin + "'";
  if (c.where.known()) name += " (" + c.where.str() + ")";
  return name;
}

double EventProgram::next_time_event(double t) const {
  double next = std::numeric_limits<double>::infinity();
  // A small margin so that an instant just handled is not found again.
  double margin = 1e-12 * std::max(1.0, std::abs(t));
  for (const auto& [condition, at] : time_conditions_)
    if (at > t + margin) next = std::min(next, at);
  next = std::min(next, tables_.next_time(t));
  next = std::min(next, delays_.next_echo(t, margin));
  for (const auto& times : sample_times_)
    next = std::min(next, times.at(times.first_after(t + margin)));
  return next;
}

bool EventProgram::sample_instant(std::size_t s, double t) const {
  return sample_times_[s].contains(t, 1e-9);
}

double EventProgram::relation_value(std::size_t condition, double g) const {
  switch (form_.hybrid.conditions[condition].op) {
    case Op::Lt: return g < 0 ? 1.0 : 0.0;
    case Op::Le: return g <= 0 ? 1.0 : 0.0;
    case Op::Gt: return g > 0 ? 1.0 : 0.0;
    case Op::Ge: return g >= 0 ? 1.0 : 0.0;
    case Op::Eq: return g == 0 ? 1.0 : 0.0;
    default: return g != 0 ? 1.0 : 0.0;
  }
}

void EventProgram::extrapolated_g(double t, const double* y, const double* yp,
                                  std::vector<double>& g) {
  const double delta = 1e-8 * std::max(1.0, std::abs(t));
  std::vector<double> ahead(y, y + layout_.slots);
  for (std::size_t k = 0; k < ahead.size(); ++k) ahead[k] += delta * yp[k];
  run(g_tape_, g_memory_, t + delta, ahead.data(), yp);
  const auto& out = g_tape_.outputs();
  g.resize(out.size());
  for (std::size_t k = 0; k < out.size(); ++k) g[k] = g_memory_[out[k]];
}

void EventProgram::update_conditions(double t, const double* y, const double* yp,
                                     const int* roots_found, bool discrete_only) {
  std::vector<double> ahead;
  extrapolated_g(t, y, yp, ahead);
  run(g_tape_, g_memory_, t, y, yp);
  const auto& out = g_tape_.outputs();
  std::vector<int> fired(form_.hybrid.conditions.size(), 0);
  if (roots_found)
    for (std::size_t k = 0; k < root_conditions_.size(); ++k) fired[root_conditions_[k]] = roots_found[k];
  for (std::size_t k = 0; k < fired.size(); ++k) {
    if (discrete_only && continuous_condition_[k]) continue;
    double g = g_memory_[out[k]];
    const Op op = form_.hybrid.conditions[k].op;
    if (fired[k] != 0) {
      // The crossing direction decides: g rising makes g > 0 true, g < 0 false.
      bool rising = fired[k] > 0;
      values_[k] = (op == Op::Gt || op == Op::Ge) == rising ? 1.0 : 0.0;
    } else if (!continuous_condition_[k] || std::abs(g) > kClearSign) {
      values_[k] = relation_value(k, g);
    } else if (std::abs(ahead[k]) > kClearSign * 1e-3 || ahead[k] != g) {
      values_[k] = relation_value(k, ahead[k]);  // at the crossing: where it is heading
    } else {
      values_[k] = relation_value(k, g);
    }
  }
}

bool EventProgram::iterate(double t, double* y, const double* yp) {
  // Modelica 8.6: the discrete equations are solved together (here by
  // repeating them until they settle), then pre() takes the new values and
  // everything repeats until pre() no longer changes.
  const auto& h = form_.hybrid;
  const auto& out = round_tape_.outputs();
  auto evaluate = [&] {
    update_conditions(t, y, yp, nullptr, /*discrete_only=*/true);
    run(round_tape_, round_memory_, t, y, yp);
  };
  for (int outer = 0; outer < kMaxIterations; ++outer) {
    bool settled = false;
    for (int inner = 0; inner < kMaxIterations && !settled; ++inner) {
      evaluate();
      bool changed = false;
      auto assign = [&](std::size_t index, double value) {
        if (values_[index] != value) {
          values_[index] = value;
          changed = true;
        }
      };
      for (std::size_t e = 0; e < h.equations.size(); ++e)
        assign(equation_target_[e], round_memory_[out[equations_at_ + e]]);
      for (std::size_t w = 0; w < whens_.size(); ++w) {
        bool fired = false;
        for (std::size_t b = 0; b < whens_[w].size(); ++b) {
          const BranchOutputs& branch = whens_[w][b];
          bool now = round_memory_[out[branch.condition]] != 0.0;
          bool rising = now && !when_memory_[w][b];
          when_memory_[w][b] = now;
          if (!rising || fired) continue;
          fired = true;
          changed = true;
          // The body in order, each equation seeing the ones before it
          // (e = r - w; u = pre(u) + k*e uses the new e).
          for (const auto& [index, output] : branch.assignments) {
            evaluate();
            values_[index] = round_memory_[out[output]];
          }
          evaluate();
          for (std::size_t r = 0; r < branch.reinits.size(); ++r) {
            auto [slot, output] = branch.reinits[r];
            y[slot] = branch.reinit_sign[r] * round_memory_[out[output]];
          }
        }
      }
      settled = !changed;
    }
    if (!settled) return false;
    bool pre_changed = false;
    for (const auto& [pre, of] : discrete_pre_) {
      pre_changed = pre_changed || values_[pre] != values_[of];
      values_[pre] = values_[of];
    }
    if (!pre_changed) return true;
    if (one_round_) {
      // Modelica 8.6 solves the continuous and discrete equations together
      // before pre() moves on: let the solver re-solve the continuous part
      // at the new discrete values, then continue (relations_changed()).
      pending_round_ = true;
      return true;
    }
  }
  return false;
}

void EventProgram::settle_when_memory(double t, const double* y, const double* yp) {
  // sample() is true only at its instant: after the event it is false again,
  // and when clauses remember their conditions as they are now.
  for (std::size_t s = 0; s < sample_times_.size(); ++s) values_[sample_offset_ + s] = 0.0;
  // What follows from sample() outside when clauses (a trigger y = sample(...))
  // falls back with it, and pre() agrees, so the next instant is an edge again.
  const auto& out = round_tape_.outputs();
  for (int round = 0; round < kMaxIterations; ++round) {
    update_conditions(t, y, yp, nullptr, /*discrete_only=*/true);
    run(round_tape_, round_memory_, t, y, yp);
    bool changed = false;
    for (std::size_t e = 0; e < form_.hybrid.equations.size(); ++e) {
      double value = round_memory_[out[equations_at_ + e]];
      if (values_[equation_target_[e]] != value) {
        values_[equation_target_[e]] = value;
        changed = true;
      }
    }
    if (!changed) break;
  }
  for (const auto& [pre, of] : discrete_pre_) values_[pre] = values_[of];
  run(round_tape_, round_memory_, t, y, yp);
  for (std::size_t w = 0; w < whens_.size(); ++w)
    for (std::size_t b = 0; b < whens_[w].size(); ++b)
      when_memory_[w][b] = round_memory_[out[whens_[w][b].condition]] != 0.0;
}

void EventProgram::initialize(double t, double* y, const double* yp) {
  tables_.set(t, values_.data() + segment_offset_);
  for (auto* memory : {&g_memory_, &round_memory_}) (*memory)[layout_.initial_flag()] = 0.0;
  for (const auto& [pre, of] : discrete_pre_) values_[pre] = values_[of];
  update_conditions(t, y, yp, nullptr, false);
  // When conditions before the start: initial() false and no sample() yet, so
  // `when initial()` and `when sample(t0, T)` fire at the start.
  run(round_tape_, round_memory_, t, y, yp);
  const auto& out = round_tape_.outputs();
  for (std::size_t w = 0; w < whens_.size(); ++w)
    for (std::size_t b = 0; b < whens_[w].size(); ++b)
      when_memory_[w][b] = round_memory_[out[whens_[w][b].condition]] != 0.0;
  for (std::size_t s = 0; s < sample_times_.size(); ++s)
    values_[sample_offset_ + s] = sample_instant(s, t) ? 1.0 : 0.0;
  for (auto* memory : {&g_memory_, &round_memory_}) (*memory)[layout_.initial_flag()] = 1.0;
  bool settled = iterate(t, y, yp);
  for (auto* memory : {&g_memory_, &round_memory_}) (*memory)[layout_.initial_flag()] = 0.0;
  if (!settled) throw ModelError("the discrete equations do not settle at initialization");
  settle_when_memory(t, y, yp);
}

void EventProgram::handle_event(double t, double* y, const double* yp, const int* roots_found) {
  // A further round of the same event, after the continuous part was solved
  // at the discrete values of the round before: pre() of continuous
  // variables keeps the left limits, sample() and when edges are spent.
  const bool continuing = pending_round_ && t == event_time_;
  pending_round_ = false;
  event_time_ = t;
  if (!continuing) {
    // The step that found this event went past it: its end is not history.
    delays_.truncate_after(t);
    record_right_limit_ = true;
    // Left limits for pre() of continuous variables.
    run(round_tape_, round_memory_, t, y, yp);
    const auto& out = round_tape_.outputs();
    for (const auto& [pre, output] : continuous_pre_) values_[pre] = round_memory_[out[output]];
    rounds_at_event_ = 0;
  } else if (++rounds_at_event_ > kMaxIterations) {
    std::string names;
    for (const auto& v : form_.hybrid.variables) names += (names.empty() ? "" : ", ") + v.name;
    throw solve::SolverError(t, "the event iteration does not settle (discrete variables: " + names + ")");
  }
  for (const auto& [pre, of] : discrete_pre_) values_[pre] = values_[of];
  tables_.set(t, values_.data() + segment_offset_);
  update_conditions(t, y, yp, roots_found, false);
  if (!continuing)
    for (std::size_t s = 0; s < sample_times_.size(); ++s)
      values_[sample_offset_ + s] = sample_instant(s, t) ? 1.0 : 0.0;
  one_round_ = true;
  bool settled = iterate(t, y, yp);
  one_round_ = false;
  if (!settled) {
    std::string names;
    for (const auto& v : form_.hybrid.variables) names += (names.empty() ? "" : ", ") + v.name;
    throw solve::SolverError(t, "the event iteration does not settle (discrete variables: " + names + ")");
  }
  // The event goes on after the continuous solve: when edges and sample()
  // stay as they are until its last round.
  if (!pending_round_) settle_when_memory(t, y, yp);
}

bool EventProgram::relations_changed(double t, const double* y, const double* yp) {
  if (pending_round_) {  // pre() moved on: another round after the continuous solve
    last_changed_ = -1;
    return true;
  }
  std::vector<double> ahead;
  extrapolated_g(t, y, yp, ahead);
  run(g_tape_, g_memory_, t, y, yp);
  const auto& out = g_tape_.outputs();
  for (std::size_t k = 0; k < form_.hybrid.conditions.size(); ++k) {
    double g = g_memory_[out[k]];
    if (continuous_condition_[k] && std::abs(g) <= kClearSign) g = ahead[k];
    if (continuous_condition_[k] && std::abs(g) <= kClearSign * 1e-3 && g == 0.0) continue;
    if (relation_value(k, g) != values_[k]) {
      last_changed_ = static_cast<int>(k);
      return true;
    }
  }
  return false;
}

std::string EventProgram::changed_relation() const {
  if (last_changed_ < 0)
    return pending_round_ ? std::string("the discrete equations (their pre() values keep changing)") : std::string();
  return describe_condition(last_changed_);
}

}  // namespace causeway::compile
