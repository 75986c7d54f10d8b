#pragma once
// Visiting a DAG without recursion: connection sets of 1e5 flows make sums
// deep enough to overflow the call stack, so every pass uses this.
#include <array>
#include <cstdint>
#include <memory>
#include <span>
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
// As linearize, into `out` (cleared first; its capacity is kept, so a pass
// that reuses one allocates nothing for small expressions).
void linearize_into(std::span<const Expr> roots, Linearized& out);

namespace detail {

// Buffers a pass borrows for its duration: passes run 1e5 times on small
// expressions while building a model, and allocating their vectors every
// time cost more than the passes. Nested passes (a pass called from
// another's callback) borrow buffers of their own. Not thread-safe, like
// the node pool.
template <class T>
class Scratch {
 public:
  Scratch() {
    auto& free = free_list();
    if (free.empty()) {
      buffer_ = new T();
    } else {
      buffer_ = free.back();
      free.pop_back();
    }
  }
  ~Scratch() { free_list().push_back(buffer_); }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;
  T& operator*() const { return *buffer_; }
  T* operator->() const { return buffer_; }

 private:
  // Never destroyed: the buffers live as long as the nodes they point at.
  static std::vector<T*>& free_list() {
    static auto* list = new std::vector<T*>();
    return *list;
  }
  T* buffer_;
};

// One counter for every traversal, so marks of different traversals never
// collide; a mark is valid only during the traversal that set it.
std::uint32_t next_epoch();

}  // namespace detail

// Calls `visit` once for every distinct node reachable from `root` (in no
// particular order); stops early when `visit` returns false. Allocates
// nothing in the common case: the cheap path for queries on small equations.
template <class Visit>
void for_each_node(const Expr& root, Visit&& visit) {
  detail::Scratch<std::vector<Expr>> scratch;
  std::vector<Expr>& stack = *scratch;
  stack.clear();
  const std::uint32_t mark = detail::next_epoch();
  root.node()->visit_epoch = mark;
  stack.push_back(root);
  while (!stack.empty()) {
    Expr n = stack.back();
    stack.pop_back();
    if (!visit(n)) break;
    for (const Expr& child : n.args()) {
      if (child.node()->visit_epoch != mark) {
        child.node()->visit_epoch = mark;
        stack.push_back(child);
      }
    }
  }
}

// The distinct nodes reachable from `roots`, children before parents.
std::vector<Expr> post_order(std::span<const Expr> roots);
inline std::vector<Expr> post_order(const Expr& root) { return post_order(std::span(&root, 1)); }

// As post_order, but nodes already in `visited` (and what is only reachable
// through them) are not entered; extends an existing order incrementally.
void append_post_order(const Expr& root, std::unordered_set<const Node*>& visited,
                       std::vector<Expr>& order);

}  // namespace causeway::symbolic
