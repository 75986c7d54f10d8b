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

namespace detail {
std::uint32_t next_epoch() {
  static std::uint32_t epoch = 0;
  return ++epoch;
}
}  // namespace detail

Linearized linearize(std::span<const Expr> roots) {
  Linearized out;
  linearize_into(roots, out);
  return out;
}

void linearize_into(std::span<const Expr> roots, Linearized& out) {
  out.nodes.clear();
  out.arguments.clear();
  out.roots.clear();
  const std::uint32_t mark = detail::next_epoch();
  detail::Scratch<std::vector<std::pair<Expr, std::uint8_t>>> scratch;
  std::vector<std::pair<Expr, std::uint8_t>>& stack = *scratch;
  stack.clear();
  auto seen = [mark](const Expr& e) { return e.node()->visit_epoch == mark; };
  for (const Expr& root : roots) {
    if (!seen(root)) {
      root.node()->visit_epoch = mark;
      stack.emplace_back(root, 0);
    }
    while (!stack.empty()) {
      auto& [node, next] = stack.back();
      if (next < node.arity()) {
        Expr child = node.arg(next++);
        if (!seen(child)) {
          child.node()->visit_epoch = mark;
          stack.emplace_back(child, 0);
        }
        continue;
      }
      std::array<std::uint32_t, 3> arguments{0, 0, 0};
      for (std::size_t k = 0; k < node.arity(); ++k) arguments[k] = node.arg(k).node()->visit_position;
      node.node()->visit_position = static_cast<std::uint32_t>(out.nodes.size());
      out.nodes.push_back(node);
      out.arguments.push_back(arguments);
      stack.pop_back();
    }
    out.roots.push_back(root.node()->visit_position);
  }
}

std::vector<Expr> post_order(std::span<const Expr> roots) { return linearize(roots).nodes; }

}  // namespace causeway::symbolic
