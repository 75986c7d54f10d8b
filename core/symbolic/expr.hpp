#pragma once
// Hash-consed expression DAG. Structurally equal expressions are the same node,
// so equality is pointer equality and common subexpressions are shared by
// construction. Nodes are immutable and live for the whole process.
//
//   Expr x = Expr::symbol(new_symbol("x"));
//   Expr e = 2.0 * sin(x) + 1.0;      // create() folds constants as it goes
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <span>
#include <string>
#include <vector>

#include "core/symbolic/op.hpp"

namespace causeway::symbolic {

using SymbolId = std::uint32_t;

class Node;

class Expr {
 public:
  Expr();                // the constant 0
  Expr(double value);    // NOLINT: a number is an expression
  Expr(int value) : Expr(static_cast<double>(value)) {}  // NOLINT

  static Expr constant(double value);
  static Expr symbol(SymbolId id);
  static Expr time();
  // The one entry point for compound nodes: folds constants and applies light
  // simplifications (x+0, x*1, x*0, --x, x^1, ...), then interns the node.
  static Expr create(Op op, std::span<const Expr> args);
  static Expr create(Op op, std::initializer_list<Expr> args);
  // This node's operation (and the data a table node carries) over new
  // arguments: what traversals use to rebuild a changed node.
  Expr with_args(std::span<const Expr> args) const;

  inline Op op() const;
  inline std::size_t arity() const;
  inline Expr arg(std::size_t i) const;
  inline std::span<const Expr> args() const;
  inline double value() const;        // Constant only
  inline SymbolId symbol_id() const;  // Symbol only

  bool is_constant() const { return op() == Op::Constant; }
  bool is_constant(double v) const { return is_constant() && value() == v; }
  bool is_symbol() const { return op() == Op::Symbol; }

  // Identity: hash-consing makes structural equality pointer equality.
  const Node* node() const { return node_; }
  bool same(const Expr& other) const { return node_ == other.node_; }
  std::size_t hash() const { return reinterpret_cast<std::uintptr_t>(node_); }

 private:
  explicit Expr(const Node* node) : node_(node) {}
  explicit Expr(std::nullptr_t) : node_(nullptr) {}
  const Node* node_;
  friend class Node;
};

// The interned node behind an Expr. Its layout is visible so that Expr's
// accessors inline; only the kernel creates nodes (Node::intern).
class Node {
 public:
  Op op;
  std::uint8_t arity = 0;
  std::uint32_t serial = 0;  // creation order, for deterministic ordering
  double value = 0.0;        // Constant
  SymbolId symbol = 0;       // Symbol
  std::uint32_t newest_arg = 0;  // the highest serial among the arguments (the intern table's key)
  // Every operation has at most three arguments: stored inline, so a node
  // costs no allocation of its own.
  Expr args_storage[3] = {Expr(nullptr), Expr(nullptr), Expr(nullptr)};
  // Scratch for linearize() (traversal.hpp): which traversal last saw the
  // node, and where it put it. Not thread-safe, like the pool itself.
  mutable std::uint32_t visit_epoch = 0;
  mutable std::uint32_t visit_position = 0;

  std::span<const Expr> args() const { return {args_storage, arity}; }
  // The one place nodes are made: returns the existing node if an equal one exists.
  static Expr intern(Op op, double value, SymbolId symbol, std::span<const Expr> args);

 private:
  Node() = default;
  friend struct NodeStorage;
};

Op Expr::op() const { return node_->op; }
std::size_t Expr::arity() const { return node_->arity; }
Expr Expr::arg(std::size_t i) const { return node_->args_storage[i]; }
std::span<const Expr> Expr::args() const { return node_->args(); }
double Expr::value() const { return node_->value; }
SymbolId Expr::symbol_id() const { return node_->symbol; }

struct ExprHash {
  std::size_t operator()(const Expr& e) const { return e.hash(); }
};
struct ExprSame {
  bool operator()(const Expr& a, const Expr& b) const { return a.same(b); }
};

// Symbols: a global table of names. Ids are dense, starting at 0.
SymbolId new_symbol(std::string name);
const std::string& symbol_name(SymbolId id);
void rename_symbol(SymbolId id, std::string name);
std::size_t symbol_count();

// Arithmetic and functions, all through Expr::create.
Expr operator+(const Expr& a, const Expr& b);
Expr operator-(const Expr& a, const Expr& b);
Expr operator*(const Expr& a, const Expr& b);
Expr operator/(const Expr& a, const Expr& b);
Expr operator-(const Expr& a);
Expr pow(const Expr& a, const Expr& b);
Expr sin(const Expr& a);
Expr cos(const Expr& a);
Expr tan(const Expr& a);
Expr asin(const Expr& a);
Expr acos(const Expr& a);
Expr atan(const Expr& a);
Expr sinh(const Expr& a);
Expr cosh(const Expr& a);
Expr tanh(const Expr& a);
Expr exp(const Expr& a);
Expr log(const Expr& a);
Expr log10(const Expr& a);
Expr sqrt(const Expr& a);
Expr abs(const Expr& a);
Expr sign(const Expr& a);
Expr atan2(const Expr& y, const Expr& x);
Expr min(const Expr& a, const Expr& b);
Expr max(const Expr& a, const Expr& b);
Expr der(const Expr& a);
Expr pre(const Expr& a);
Expr no_event(const Expr& a);
// e at time - T; T over parameters, T > 0.
Expr delay(const Expr& e, const Expr& T);
Expr if_then_else(const Expr& condition, const Expr& then_value, const Expr& else_value);
// Relations (named, so that operator< stays free for containers).
Expr less(const Expr& a, const Expr& b);
Expr less_equal(const Expr& a, const Expr& b);
Expr greater(const Expr& a, const Expr& b);
Expr greater_equal(const Expr& a, const Expr& b);

}  // namespace causeway::symbolic
