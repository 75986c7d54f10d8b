#pragma once
// Test helper: the CSC pattern of a full n×n matrix (entries column by column).
#include "core/solve/dae_problem.hpp"

namespace causeway::solve::testing {

inline SparsityPattern dense_pattern(int n) {
  SparsityPattern pattern;
  pattern.size = n;
  for (int column = 0; column < n; ++column) {
    pattern.column_starts.push_back(column * n);
    for (int row = 0; row < n; ++row) pattern.row_indices.push_back(row);
  }
  pattern.column_starts.push_back(n * n);
  return pattern;
}

}  // namespace causeway::solve::testing
