#pragma once
// Queries and rewrites over expressions. All memoize over shared nodes, so they
// run in time linear in the DAG size, not the tree size.
#include <functional>
#include <optional>
#include <unordered_map>
#include <vector>

#include "core/symbolic/expr.hpp"
#include "core/symbolic/symbol_map.hpp"

namespace causeway::symbolic {

// The distinct symbols in `e`, ascending by id (the order they were declared).
std::vector<SymbolId> symbols_of(const Expr& e);
bool depends_on(const Expr& e, SymbolId id);
bool contains_op(const Expr& e, Op op);

// Bottom-up rewrite: `rule` sees each node with its arguments already
// rewritten and returns a replacement, or nullopt to rebuild the node as is.
Expr rewrite(const Expr& e, const std::function<std::optional<Expr>(const Expr&)>& rule);
Expr substitute(const Expr& e, const std::unordered_map<SymbolId, Expr>& replacement);
Expr substitute(const Expr& e, const SymbolMap<Expr>& replacement);

// Numerical value. `symbol_value` gives each symbol's value; relations give 1 or 0.
double evaluate(const Expr& e, const std::function<double(SymbolId)>& symbol_value,
                double time = 0.0);

}  // namespace causeway::symbolic
