// Tests of core/compile/compiled_dae.cpp: the residual tape and the iteration
// matrix dF/dy + cj dF/dy' against central finite differences.
#include "core/compile/compiled_dae.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/symbolic/analysis.hpp"
#include "tests/core/compile/model_fixture.hpp"

namespace causeway::compile {
namespace {

// Dense finite-difference iteration matrix of F at (t, y, yp).
std::vector<double> finite_difference_matrix(CompiledDae& dae, double t, std::vector<double> y,
                                             std::vector<double> yp, double cj) {
  const int n = dae.size();
  std::vector<double> dense(n * n, 0.0), plus(n), minus(n);
  for (int j = 0; j < n; ++j) {
    for (int pass = 0; pass < 2; ++pass) {
      std::vector<double>& v = pass == 0 ? y : yp;
      double weight = pass == 0 ? 1.0 : cj;
      double saved = v[j];
      double h = 1e-6 * std::max(1.0, std::abs(saved));
      v[j] = saved + h;
      EXPECT_TRUE(dae.residual(t, y.data(), yp.data(), plus.data()));
      v[j] = saved - h;
      EXPECT_TRUE(dae.residual(t, y.data(), yp.data(), minus.data()));
      v[j] = saved;
      for (int i = 0; i < n; ++i) dense[i * n + j] += weight * (plus[i] - minus[i]) / (2 * h);
    }
  }
  return dense;
}

void expect_jacobian_matches_finite_differences(const std::string& example, unsigned seed) {
  analysis::DaeForm form = testing::analyzed_example(example);
  CompiledDae dae(form);
  const int n = dae.size();
  ASSERT_GT(n, 0);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> offset(-0.1, 0.1), slope(-1.0, 1.0);
  std::vector<double> y(n), yp(n);
  for (int k = 0; k < n; ++k) {
    y[k] = form.slots[k].start + offset(rng);
    yp[k] = slope(rng);
  }
  const double t = 0.3e-3, cj = 250.0;
  const auto& pattern = dae.jacobian_pattern();
  ASSERT_EQ(pattern.size, n);
  ASSERT_EQ(static_cast<int>(pattern.column_starts.size()), n + 1);
  std::vector<double> values(pattern.nonzeros());
  ASSERT_TRUE(dae.jacobian(t, y.data(), yp.data(), cj, values.data()));
  std::vector<double> dense(n * n, 0.0);
  for (int j = 0; j < n; ++j)
    for (int k = pattern.column_starts[j]; k < pattern.column_starts[j + 1]; ++k)
      dense[pattern.row_indices[k] * n + j] = values[k];
  std::vector<double> reference = finite_difference_matrix(dae, t, y, yp, cj);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      double expected = reference[i * n + j];
      EXPECT_NEAR(dense[i * n + j], expected, 1e-6 * std::max(1.0, std::abs(expected)))
          << example << ": entry (" << i << ", " << j << ") of "
          << form.describe(form.residuals[i].origin) << " / " << form.slots[j].name;
    }
}

TEST(CompiledDae, JacobianOfThePendulumMatchesFiniteDifferences) {
  expect_jacobian_matches_finite_differences("examples/mechanics/pendulum_cartesian.yaml", 1);
  expect_jacobian_matches_finite_differences("examples/mechanics/pendulum_cartesian.yaml", 2);
}

TEST(CompiledDae, JacobianOfTheSeriesRlcMatchesFiniteDifferences) {
  expect_jacobian_matches_finite_differences("examples/electrical/series_rlc.yaml", 3);
  expect_jacobian_matches_finite_differences("examples/electrical/series_rlc.yaml", 4);
}

TEST(CompiledDae, ResidualIsTheFormsResidualEvaluated) {
  analysis::DaeForm form = testing::analyzed_example("examples/electrical/series_rlc.yaml");
  CompiledDae dae(form);
  const int n = dae.size();
  std::vector<double> y(n), yp(n), r(n);
  for (int k = 0; k < n; ++k) {
    y[k] = 0.1 * (k + 1);
    yp[k] = -0.7 * k;
  }
  const double t = 2e-3;
  ASSERT_TRUE(dae.residual(t, y.data(), yp.data(), r.data()));
  auto value = [&](symbolic::SymbolId s) {
    for (int k = 0; k < n; ++k) {
      if (form.slots[k].symbol == s) return y[k];
      if (form.slots[k].differential && form.slots[k].derivative == s) return yp[k];
    }
    for (const auto& p : form.parameters)
      if (p.symbol == s) return p.value;
    throw std::logic_error("unexpected symbol");
  };
  for (int k = 0; k < n; ++k)
    EXPECT_DOUBLE_EQ(r[k], symbolic::evaluate(form.residuals[k].expr, value, t));
}

TEST(CompiledDae, DifferentialIdsAndNames) {
  analysis::DaeForm form = testing::analyzed_example("examples/electrical/series_rlc.yaml");
  CompiledDae dae(form);
  std::vector<double> ids = dae.differential_ids();
  ASSERT_EQ(static_cast<int>(ids.size()), dae.size());
  int differential = 0;
  for (int k = 0; k < dae.size(); ++k) {
    EXPECT_EQ(ids[k], form.slots[k].differential ? 1.0 : 0.0);
    differential += ids[k] == 1.0;
    EXPECT_EQ(dae.unknown_name(k), form.slots[k].name);
    EXPECT_GT(dae.nominal(k), 0.0);
  }
  EXPECT_EQ(differential, 2);  // C.v and L.i
  EXPECT_GT(dae.tape_instructions(), 0u);
}

TEST(CompiledDae, NonFiniteResidualIsReported) {
  double values[3] = {1.0, std::nan(""), 2.0};
  EXPECT_FALSE(all_finite(values, 3));
  EXPECT_TRUE(all_finite(values, 1));
  double infinite[1] = {INFINITY};
  EXPECT_FALSE(all_finite(infinite, 1));
}

}  // namespace
}  // namespace causeway::compile
