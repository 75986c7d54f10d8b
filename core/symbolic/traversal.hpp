#pragma once
// Visiting a DAG without recursion: connection sets of 1e5 flows make sums
// deep enough to overflow the call stack, so every pass uses this.
#include <unordered_set>
#include <vector>

#include "core/symbolic/expr.hpp"

namespace causeway::symbolic {

// The distinct nodes reachable from `roots`, children before parents.
std::vector<Expr> post_order(std::span<const Expr> roots);
inline std::vector<Expr> post_order(const Expr& root) { return post_order(std::span(&root, 1)); }

// As above, but nodes in `skip` (and what is only reachable through them) are
// not entered; used to extend an existing order incrementally.
void append_post_order(const Expr& root, std::unordered_set<const Node*>& visited,
                       std::vector<Expr>& order);

}  // namespace causeway::symbolic
