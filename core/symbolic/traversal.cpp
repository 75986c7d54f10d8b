#include "core/symbolic/traversal.hpp"

namespace causeway::symbolic {

void append_post_order(const Expr& root, std::unordered_set<const Node*>& visited,
                       std::vector<Expr>& order) {
  if (visited.count(root.node())) return;
  // Each frame: a node and the index of the next child to enter.
  std::vector<std::pair<Expr, std::size_t>> stack;
  stack.emplace_back(root, 0);
  visited.insert(root.node());
  while (!stack.empty()) {
    auto& [node, next] = stack.back();
    if (next < node.arity()) {
      Expr child = node.arg(next++);
      if (visited.insert(child.node()).second) stack.emplace_back(child, 0);
    } else {
      order.push_back(node);
      stack.pop_back();
    }
  }
}

std::vector<Expr> post_order(std::span<const Expr> roots) {
  std::unordered_set<const Node*> visited;
  std::vector<Expr> order;
  for (const Expr& r : roots) append_post_order(r, visited, order);
  return order;
}

}  // namespace causeway::symbolic
