#pragma once
// The interned node behind an Expr. Private to the symbolic kernel: everything
// outside uses Expr's accessors.
#include <vector>

#include "core/symbolic/expr.hpp"

namespace causeway::symbolic {

class Node {
 public:
  Op op;
  double value = 0.0;       // Constant
  SymbolId symbol = 0;      // Symbol
  std::uint32_t serial = 0; // creation order, for deterministic ordering
  std::vector<Expr> args;

  // The one place nodes are made: returns the existing node if an equal one exists.
  static Expr intern(Op op, double value, SymbolId symbol, std::span<const Expr> args);

 private:
  Node() = default;
};

}  // namespace causeway::symbolic
