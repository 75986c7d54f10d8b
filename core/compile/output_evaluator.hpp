#pragma once
// Values of any model variable from IDA's (t, y, y'): slots directly,
// eliminated variables through their assignments, aliases through theirs.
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
  std::size_t size() const { return tape_.outputs().size(); }

 private:
  InputLayout layout_;
  Tape tape_;
  std::vector<double> memory_;
  const std::vector<double>* discrete_ = nullptr;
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
  symbolic::SymbolMap<symbolic::Expr> replacement_;
};

}  // namespace causeway::compile
