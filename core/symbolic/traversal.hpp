#pragma once
// Visiting a DAG without recursion: connection sets of 1e5 flows make sums
// deep enough to overflow the call stack, so every pass uses this.
#include <array>
#include <cstdint>
#include <functional>
#include <unordered_set>
#include <vector>

#include "core/symbolic/expr.hpp"

namespace causeway::symbolic {

// A DAG flattened for one pass: the distinct nodes reachable from the roots,
// children before parents, with each node's arguments given as positions in
// that list, so a pass keeps its per-node results in plain vectors.
struct Linearized {
  std::vector<Expr> nodes;
  std::vector<std::array<std::uint32_t, 3>> arguments;  // positions of each node's arguments
  std::vector<std::uint32_t> roots;                     // positions of the roots, in order
};
Linearized linearize(std::span<const Expr> roots);
inline Linearized linearize(const Expr& root) { return linearize(std::span(&root, 1)); }

// Calls `visit` once for every distinct node reachable from `root` (in no
// particular order); stops early when `visit` returns false. Allocates
// nothing in the common case: the cheap path for queries on small equations.
void for_each_node(const Expr& root, const std::function<bool(const Expr&)>& visit);

// The distinct nodes reachable from `roots`, children before parents.
std::vector<Expr> post_order(std::span<const Expr> roots);
inline std::vector<Expr> post_order(const Expr& root) { return post_order(std::span(&root, 1)); }

// As post_order, but nodes already in `visited` (and what is only reachable
// through them) are not entered; extends an existing order incrementally.
void append_post_order(const Expr& root, std::unordered_set<const Node*>& visited,
                       std::vector<Expr>& order);

}  // namespace causeway::symbolic
