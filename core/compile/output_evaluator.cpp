#include "core/compile/output_evaluator.hpp"

#include <cstring>

#include "core/symbolic/analysis.hpp"

namespace causeway::compile {

using symbolic::Expr;

VariableExpressions::VariableExpressions(const analysis::DaeForm& form) {
  // Assignments are already over slots; aliases may point at assigned variables.
  for (const auto& a : form.assignments) replacement_.emplace(a.symbol, a.value);
  for (const auto& alias : form.aliases)
    replacement_.emplace(alias.symbol, symbolic::substitute(alias.value, replacement_));
}

Expr VariableExpressions::of(symbolic::SymbolId symbol) const {
  const Expr* found = replacement_.find(symbol);
  return found ? *found : Expr::symbol(symbol);
}

Expr VariableExpressions::in_slots(const Expr& e) const { return symbolic::substitute(e, replacement_); }

OutputEvaluator::OutputEvaluator(const analysis::DaeForm& form, const std::vector<Expr>& outputs)
    : layout_(form) {
  tape_ = layout_.builder().build(outputs);
  memory_ = tape_.fresh_memory();
  layout_.write_parameters(form, memory_.data());
}

void OutputEvaluator::evaluate(double t, const double* y, const double* yp, double* values) {
  std::memcpy(memory_.data() + layout_.y(0), y, layout_.slots * sizeof(double));
  std::memcpy(memory_.data() + layout_.yp(0), yp, layout_.slots * sizeof(double));
  memory_[layout_.time()] = t;
  if (discrete_) layout_.write_discretes(discrete_->data(), memory_.data());
  tape_.run(memory_.data());
  const auto& outputs = tape_.outputs();
  for (std::size_t k = 0; k < outputs.size(); ++k) values[k] = memory_[outputs[k]];
}

}  // namespace causeway::compile
