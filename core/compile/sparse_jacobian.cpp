#include "core/compile/sparse_jacobian.hpp"

#include "core/symbolic/differentiate.hpp"
#include "core/symbolic/symbol_map.hpp"

namespace causeway::compile {

using symbolic::Expr;

namespace {

// wanted[id] != 0 for the given symbols.
std::vector<std::uint8_t> marks(std::span<const symbolic::SymbolId> symbols) {
  std::vector<std::uint8_t> wanted;
  for (symbolic::SymbolId s : symbols) {
    if (s >= wanted.size()) wanted.resize(s + 1, 0);
    wanted[s] = 1;
  }
  return wanted;
}

}  // namespace

ResidualGradients::ResidualGradients(std::span<const Expr> residuals,
                                     std::span<const symbolic::SymbolId> unknowns) {
  const std::vector<std::uint8_t> wanted = marks(unknowns);
  starts_.reserve(residuals.size() + 1);
  starts_.push_back(0);
  std::vector<std::pair<symbolic::SymbolId, Expr>> row;
  for (const Expr& r : residuals) {
    symbolic::gradient_into(r, row, wanted);
    partials_.insert(partials_.end(), row.begin(), row.end());
    starts_.push_back(static_cast<std::uint32_t>(partials_.size()));
  }
}

SymbolicJacobian symbolic_jacobian(const std::vector<Expr>& residuals, int columns,
                                   const std::vector<ColumnSymbol>& column_symbols,
                                   const ResidualGradients* known) {
  symbolic::SymbolMap<const ColumnSymbol*> by_symbol;
  std::vector<symbolic::SymbolId> symbols;
  symbols.reserve(column_symbols.size());
  for (const auto& c : column_symbols) {
    by_symbol[c.symbol] = &c;
    symbols.push_back(c.symbol);
  }
  const std::vector<std::uint8_t> wanted = marks(symbols);

  // Entries row by row; then placed column by column (a counting sort), so
  // rows stay ascending within each column.
  struct Entry {
    int column, row;
    Expr value;
  };
  std::vector<Entry> entries;
  entries.reserve(3 * residuals.size());
  std::vector<std::pair<symbolic::SymbolId, Expr>> computed;
  for (int row = 0; row < static_cast<int>(residuals.size()); ++row) {
    std::span<const std::pair<symbolic::SymbolId, Expr>> partials;
    if (known && static_cast<std::size_t>(row) < known->size()) {
      partials = known->of(row);
    } else {
      symbolic::gradient_into(residuals[row], computed, wanted);
      partials = computed;
    }
    for (const auto& [symbol, partial] : partials) {
      const ColumnSymbol* const* column = by_symbol.find(symbol);
      if (!column) continue;  // a parameter or time
      entries.push_back({(*column)->column, row, (*column)->weight * partial});
    }
  }
  std::vector<int> starts(columns + 1, 0);
  for (const Entry& e : entries) ++starts[e.column + 1];
  for (int c = 0; c < columns; ++c) starts[c + 1] += starts[c];
  std::vector<int> order(entries.size());
  {
    std::vector<int> next(starts.begin(), starts.end() - 1);
    for (std::size_t k = 0; k < entries.size(); ++k) order[next[entries[k].column]++] = static_cast<int>(k);
  }

  SymbolicJacobian jacobian;
  jacobian.pattern.size = columns;
  jacobian.pattern.column_starts.assign(columns + 1, 0);
  jacobian.pattern.row_indices.reserve(entries.size());
  jacobian.entries.reserve(entries.size());
  const Entry* previous = nullptr;
  for (int k : order) {
    const Entry& entry = entries[k];
    bool same_place = previous && entry.column == previous->column && entry.row == previous->row;
    previous = &entry;
    if (same_place) {  // y_j and y'_j in one residual share one entry
      jacobian.entries.back() = jacobian.entries.back() + entry.value;
      continue;
    }
    jacobian.pattern.row_indices.push_back(entry.row);
    jacobian.entries.push_back(entry.value);
    jacobian.pattern.column_starts[entry.column + 1]++;
  }
  for (int c = 0; c < columns; ++c) jacobian.pattern.column_starts[c + 1] += jacobian.pattern.column_starts[c];
  return jacobian;
}

}  // namespace causeway::compile
