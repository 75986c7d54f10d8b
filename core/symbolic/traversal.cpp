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

namespace {
// One counter for every traversal, so marks of different traversals never
// collide; a mark is valid only during the traversal that set it.
std::uint32_t next_epoch() {
  static std::uint32_t epoch = 0;
  return ++epoch;
}
}  // namespace

void for_each_node(const Expr& root, const std::function<bool(const Expr&)>& visit) {
  // A reused stack for the outermost traversal; nested ones (from `visit`) get their own.
  static std::vector<Expr> shared_stack;
  static bool in_use = false;
  std::vector<Expr> own_stack;
  bool nested = in_use;
  std::vector<Expr>& stack = nested ? own_stack : shared_stack;
  in_use = true;
  stack.clear();
  const std::uint32_t mark = next_epoch();
  root.node()->visit_epoch = mark;
  stack.push_back(root);
  bool go_on = true;
  while (!stack.empty() && go_on) {
    Expr n = stack.back();
    stack.pop_back();
    go_on = visit(n);
    for (std::size_t k = 0; k < n.arity(); ++k) {
      const Node* child = n.arg(k).node();
      if (child->visit_epoch != mark) {
        child->visit_epoch = mark;
        stack.push_back(n.arg(k));
      }
    }
  }
  if (!nested) in_use = false;
}

Linearized linearize(std::span<const Expr> roots) {
  const std::uint32_t mark = next_epoch();
  Linearized out;
  std::vector<std::pair<Expr, std::uint8_t>> stack;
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
  return out;
}

std::vector<Expr> post_order(std::span<const Expr> roots) { return linearize(roots).nodes; }

}  // namespace causeway::symbolic
