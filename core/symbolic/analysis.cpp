#include "core/symbolic/analysis.hpp"

#include <unordered_set>

#include "core/common/error.hpp"
#include "core/symbolic/numeric.hpp"
#include "core/symbolic/traversal.hpp"

namespace causeway::symbolic {

std::vector<SymbolId> symbols_of(const Expr& e) {
  std::vector<SymbolId> result;
  for (const Expr& n : post_order(e))
    if (n.is_symbol()) result.push_back(n.symbol_id());
  return result;
}

bool depends_on(const Expr& e, SymbolId id) {
  for (const Expr& n : post_order(e))
    if (n.is_symbol() && n.symbol_id() == id) return true;
  return false;
}

bool contains_op(const Expr& e, Op op) {
  for (const Expr& n : post_order(e))
    if (n.op() == op) return true;
  return false;
}

Expr rewrite(const Expr& e, const std::function<std::optional<Expr>(const Expr&)>& rule) {
  std::unordered_map<const Node*, Expr> done;
  for (const Expr& n : post_order(e)) {
    Expr rebuilt = n;
    if (n.arity() > 0) {
      std::vector<Expr> args;
      args.reserve(n.arity());
      bool changed = false;
      for (const Expr& a : n.args()) {
        const Expr& r = done.at(a.node());
        changed = changed || !r.same(a);
        args.push_back(r);
      }
      if (changed) rebuilt = Expr::create(n.op(), args);
    }
    if (auto replaced = rule(rebuilt)) rebuilt = *replaced;
    done.emplace(n.node(), rebuilt);
  }
  return done.at(e.node());
}

Expr substitute(const Expr& e, const std::unordered_map<SymbolId, Expr>& replacement) {
  return rewrite(e, [&](const Expr& n) -> std::optional<Expr> {
    if (!n.is_symbol()) return std::nullopt;
    auto it = replacement.find(n.symbol_id());
    if (it == replacement.end()) return std::nullopt;
    return it->second;
  });
}

double evaluate(const Expr& e, const std::function<double(SymbolId)>& symbol_value, double time) {
  std::unordered_map<const Node*, double> value;
  for (const Expr& n : post_order(e)) {
    double v = 0.0;
    switch (n.op()) {
      case Op::Constant: v = n.value(); break;
      case Op::Symbol: v = symbol_value(n.symbol_id()); break;
      case Op::Time: v = time; break;
      case Op::Initial: v = 0.0; break;
      default: {
        if (!is_numeric(n.op()))
          throw ModelError("cannot evaluate " + std::string(function_name(n.op())) +
                           "() here: it needs a simulation");
        double a[3] = {0, 0, 0};
        for (std::size_t k = 0; k < n.arity() && k < 3; ++k) a[k] = value.at(n.arg(k).node());
        v = apply_op(n.op(), a[0], a[1], a[2]);
      }
    }
    value.emplace(n.node(), v);
  }
  return value.at(e.node());
}

}  // namespace causeway::symbolic
