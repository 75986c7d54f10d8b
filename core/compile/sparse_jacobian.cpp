#include "core/compile/sparse_jacobian.hpp"

#include <algorithm>
#include <unordered_map>

#include "core/symbolic/differentiate.hpp"

namespace causeway::compile {

using symbolic::Expr;

SymbolicJacobian symbolic_jacobian(const std::vector<Expr>& residuals, int columns,
                                   const std::vector<ColumnSymbol>& column_symbols) {
  std::unordered_map<symbolic::SymbolId, const ColumnSymbol*> by_symbol;
  for (const auto& c : column_symbols) by_symbol[c.symbol] = &c;

  struct Entry {
    int column, row;
    Expr value;
  };
  std::vector<Entry> entries;
  for (int row = 0; row < static_cast<int>(residuals.size()); ++row) {
    for (const auto& [symbol, partial] : symbolic::gradient(residuals[row])) {
      auto it = by_symbol.find(symbol);
      if (it == by_symbol.end()) continue;  // a parameter or time
      entries.push_back({it->second->column, row, it->second->weight * partial});
    }
  }
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    return a.column != b.column ? a.column < b.column : a.row < b.row;
  });

  SymbolicJacobian jacobian;
  jacobian.pattern.size = columns;
  jacobian.pattern.column_starts.assign(columns + 1, 0);
  for (std::size_t k = 0; k < entries.size(); ++k) {
    bool same_place = !jacobian.entries.empty() && entries[k].column == entries[k - 1].column &&
                      entries[k].row == entries[k - 1].row;
    if (same_place) {  // y_j and y'_j in one residual share one entry
      jacobian.entries.back() = jacobian.entries.back() + entries[k].value;
      continue;
    }
    jacobian.pattern.row_indices.push_back(entries[k].row);
    jacobian.entries.push_back(entries[k].value);
    jacobian.pattern.column_starts[entries[k].column + 1]++;
  }
  for (int c = 0; c < columns; ++c) jacobian.pattern.column_starts[c + 1] += jacobian.pattern.column_starts[c];
  return jacobian;
}

}  // namespace causeway::compile
