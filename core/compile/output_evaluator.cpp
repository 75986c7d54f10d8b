#include "core/compile/output_evaluator.hpp"

#include <cstring>

#include "core/symbolic/analysis.hpp"

namespace causeway::compile {

using symbolic::Expr;

VariableExpressions::VariableExpressions(const analysis::DaeForm& form) {
  // Assignments are already over slots; aliases may point at assigned variables.
  for (const auto& a : form.assignments) replacement_.emplace(a.symbol, a.value);
  alias_symbols_.reserve(form.aliases.size());
  alias_values_.reserve(form.aliases.size());
  for (const auto& alias : form.aliases) {
    // The first definition of a symbol counts, and an assignment before an alias.
    if (replacement_.contains(alias.symbol) || alias_index_.contains(alias.symbol)) continue;
    alias_index_[alias.symbol] = static_cast<std::uint32_t>(alias_symbols_.size());
    alias_symbols_.push_back(alias.symbol);
    alias_values_.push_back(alias.value);
  }
  resolved_.assign(alias_symbols_.size(), false);
}

void VariableExpressions::resolve(std::uint32_t alias) const {
  if (resolved_[alias]) return;
  // The aliases an alias's value names (none, after alias elimination), each
  // before the one naming it: an explicit stack, as chains may be long.
  auto aliases_named = [&](std::uint32_t k, auto&& each) {
    for (symbolic::SymbolId s : symbolic::symbols_of(alias_values_[k]))
      if (const std::uint32_t* j = alias_index_.find(s)) each(*j);
  };
  std::vector<std::uint32_t> stack{alias};
  while (!stack.empty()) {
    std::uint32_t k = stack.back();
    if (resolved_[k]) {
      stack.pop_back();
      continue;
    }
    bool waiting = false;
    bool names_aliases = false;
    aliases_named(k, [&](std::uint32_t j) {
      names_aliases = true;
      if (j < k && !resolved_[j]) {
        stack.push_back(j);
        waiting = true;
      }
    });
    if (waiting) continue;
    Expr value;
    if (!names_aliases) {
      // Resolved aliases in replacement_ do not occur in the value.
      value = symbolic::substitute(alias_values_[k], replacement_);
    } else {
      value = symbolic::rewrite(alias_values_[k], [&](const Expr& n) -> std::optional<Expr> {
        if (!n.is_symbol()) return std::nullopt;
        const std::uint32_t* j = alias_index_.find(n.symbol_id());
        if (j && *j >= k) return std::nullopt;  // a later alias: not substituted
        const Expr* r = replacement_.find(n.symbol_id());
        return r ? std::optional<Expr>(*r) : std::nullopt;
      });
    }
    replacement_[alias_symbols_[k]] = value;
    resolved_[k] = true;
    stack.pop_back();
  }
}

Expr VariableExpressions::of(symbolic::SymbolId symbol) const {
  if (const std::uint32_t* k = alias_index_.find(symbol)) resolve(*k);
  const Expr* found = replacement_.find(symbol);
  return found ? *found : Expr::symbol(symbol);
}

Expr VariableExpressions::in_slots(const Expr& e) const {
  for (symbolic::SymbolId s : symbolic::symbols_of(e))
    if (const std::uint32_t* k = alias_index_.find(s)) resolve(*k);
  return symbolic::substitute(e, replacement_);
}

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
  if (write_delayed_) write_delayed_(t, memory_.data());
  tape_.run(memory_.data());
  const auto& outputs = tape_.outputs();
  for (std::size_t k = 0; k < outputs.size(); ++k) values[k] = memory_[outputs[k]];
}

}  // namespace causeway::compile
