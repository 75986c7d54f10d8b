#include "core/solve/klu_solver.hpp"

#include <gtest/gtest.h>

#include "dense_pattern.hpp"

namespace causeway::solve {
namespace {

using testing::dense_pattern;

TEST(KluSolver, SolvesAndRefactorsWithNewValues) {
  KluSolver lu(dense_pattern(2));
  // Column-major [[2, 1], [1, 3]]: x = (1, 2) gives b = (4, 7).
  std::vector<double> values = {2, 1, 1, 3};
  ASSERT_TRUE(lu.factor(values.data()));
  std::vector<double> rhs = {4, 7};
  lu.solve(rhs.data());
  EXPECT_NEAR(rhs[0], 1, 1e-14);
  EXPECT_NEAR(rhs[1], 2, 1e-14);
  // [[0, 1], [1, 0]] needs other pivots than the first matrix: swapped entries.
  values = {0, 1, 1, 0};
  ASSERT_TRUE(lu.factor(values.data()));
  rhs = {5, 6};
  lu.solve(rhs.data());
  EXPECT_NEAR(rhs[0], 6, 1e-14);
  EXPECT_NEAR(rhs[1], 5, 1e-14);
}

TEST(KluSolver, NewPivotsOnRequestAndZeroPivotReported) {
  KluSolver lu(dense_pattern(2));
  std::vector<double> values = {1, 1e-12, 1e-12, 1};  // pivots on the diagonal
  ASSERT_TRUE(lu.factor(values.data()));
  // After a switching the diagonal is tiny: reusing its pivots would lose
  // every digit, new ones solve exactly.
  values = {1e-12, 1, 1, 1e-12};
  ASSERT_TRUE(lu.factor_with_new_pivots(values.data()));
  std::vector<double> rhs = {3, 2};  // x = (2, 3) up to 1e-12
  lu.solve(rhs.data());
  EXPECT_NEAR(rhs[0], 2, 1e-11);
  EXPECT_NEAR(rhs[1], 3, 1e-11);
  EXPECT_FALSE(lu.zero_pivot());
  values = {1, 2, 2, 4};  // rank 1
  EXPECT_FALSE(lu.factor_with_new_pivots(values.data()));
  EXPECT_TRUE(lu.zero_pivot() || lu.rcond() < KluSolver::kSingularRcond);
}

TEST(KluSolver, ReportsSingularMatrixAndItsColumn) {
  KluSolver lu(dense_pattern(3));
  // Column 2 equals column 0 + column 1.
  std::vector<double> values = {1, 0, 2, 0, 1, 3, 1, 1, 5};
  EXPECT_FALSE(lu.factor(values.data()));
  EXPECT_NE(lu.failure().find("singular"), std::string::npos) << lu.failure();
  EXPECT_EQ(lu.singular_columns().size(), 1u);
}

TEST(KluSolver, ReportsStructurallySingularPattern) {
  SparsityPattern pattern;  // column 1 is empty
  pattern.size = 2;
  pattern.column_starts = {0, 2, 2};
  pattern.row_indices = {0, 1};
  KluSolver lu(pattern);
  std::vector<double> values = {1, 1};
  EXPECT_FALSE(lu.factor(values.data()));
  EXPECT_NE(lu.failure().find("structurally singular"), std::string::npos) << lu.failure();
}

}  // namespace
}  // namespace causeway::solve
