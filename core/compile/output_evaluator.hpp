#pragma once
// Values of any model variable from IDA's (t, y, y'): slots directly,
// eliminated variables through their assignments, aliases through theirs.
#include <functional>
#include <string>
#include <vector>

#include "core/analysis/dae_form.hpp"
#include "core/compile/input_layout.hpp"
#include "core/compile/tape.hpp"
#include "core/symbolic/symbol_map.hpp"

namespace causeway::compile {

class OutputEvaluator {
 public:
  OutputEvaluator(const analysis::DaeForm& form, const std::vector<symbolic::Expr>& outputs);
  void evaluate(double t, const double* y, const double* yp, double* values);
  // The discrete values outputs are computed with (owned by the event program).
  void bind_discrete_values(const std::vector<double>* values) { discrete_ = values; }
  // Writes the values of delay() at t into a tape memory (EventProgram::write_delayed_values).
  void bind_delayed_values(std::function<void(double, double*)> write) { write_delayed_ = std::move(write); }
  std::size_t size() const { return tape_.outputs().size(); }

 private:
  InputLayout layout_;
  Tape tape_;
  std::vector<double> memory_;
  const std::vector<double>* discrete_ = nullptr;
  std::function<void(double, double*)> write_delayed_;
};

// The expression of variable `symbol` in terms of tape inputs (slots,
// derivatives, parameters): follows aliases and assignments.
class VariableExpressions {
 public:
  explicit VariableExpressions(const analysis::DaeForm& form);
  symbolic::Expr of(symbolic::SymbolId symbol) const;
  // `e` with every eliminated variable replaced by its expression.
  symbolic::Expr in_slots(const symbolic::Expr& e) const;

 private:
  // An alias is put in terms of slots when first asked for: a model of 1e5
  // cells has 1e5 aliases, and a run asks for a few. Alias k is its value
  // with the assignments and the aliases before it substituted.
  void resolve(std::uint32_t alias) const;

  mutable symbolic::SymbolMap<symbolic::Expr> replacement_;  // assignments, resolved aliases
  symbolic::SymbolMap<std::uint32_t> alias_index_;           // alias symbol → k
  std::vector<symbolic::SymbolId> alias_symbols_;
  std::vector<symbolic::Expr> alias_values_;  // as in the DaeForm
  mutable std::vector<bool> resolved_;
};

}  // namespace causeway::compile
