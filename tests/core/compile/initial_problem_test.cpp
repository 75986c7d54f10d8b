// Tests of core/compile/initial_problem.cpp: the square initialization system
// solved by Newton gives consistent y, y' with known values.
#include "core/compile/initial_problem.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/compile/compiled_dae.hpp"
#include "core/solve/newton.hpp"
#include "tests/core/compile/model_fixture.hpp"

namespace causeway::compile {
namespace {

using testing::slot_index;

struct Consistent {
  std::vector<double> y, yp;
};

Consistent initialize(const analysis::DaeForm& form, double t0) {
  InitialProblem problem(form, t0);
  EXPECT_EQ(problem.size(), static_cast<int>(form.slots.size() + form.initial_conditions.size()));
  std::vector<double> x = problem.start_guess();
  solve::NewtonResult result = solve::newton_solve(problem, x);
  EXPECT_TRUE(result.converged) << result.failure;
  std::vector<double> r(problem.size());
  EXPECT_TRUE(problem.residual(x.data(), r.data()));
  for (int k = 0; k < problem.size(); ++k) EXPECT_NEAR(r[k], 0.0, 1e-9) << problem.equation_name(k);
  Consistent c;
  problem.split(x, c.y, c.yp);
  // The DAE itself holds at t0 with these values.
  CompiledDae dae(form);
  std::vector<double> f(dae.size());
  EXPECT_TRUE(dae.residual(t0, c.y.data(), c.yp.data(), f.data()));
  for (int k = 0; k < dae.size(); ++k)
    EXPECT_NEAR(f[k], 0.0, 1e-9) << form.describe(form.residuals[k].origin);
  return c;
}

TEST(InitialProblem, SeriesRlcStartsAtRestWithTheFullStepAcrossTheInductor) {
  analysis::DaeForm form = testing::analyzed_example("examples/electrical/series_rlc.yaml");
  Consistent c = initialize(form, 0.0);
  EXPECT_NEAR(c.y[slot_index(form, "C.v")], 0.0, 1e-12);
  EXPECT_NEAR(c.y[slot_index(form, "L.i")], 0.0, 1e-12);
  // L der(i) = V - R i - C.v = 10 V at t = 0: der(L.i) = 10 V / 10 mH.
  EXPECT_NEAR(c.yp[slot_index(form, "L.i")], 1000.0, 1e-6);
  EXPECT_NEAR(c.yp[slot_index(form, "C.v")], 0.0, 1e-9);
}

TEST(InitialProblem, PendulumFollowsTheConstraintAndItsDerivatives) {
  analysis::DaeForm form = testing::analyzed_example("examples/mechanics/pendulum_cartesian.yaml");
  Consistent c = initialize(form, 0.0);
  const double theta0 = M_PI / 6, g = 9.81;
  EXPECT_NEAR(c.y[slot_index(form, "x")], std::sin(theta0), 1e-12);
  EXPECT_NEAR(c.y[slot_index(form, "vx")], 0.0, 1e-12);
  // m der(vx) = -x F / L with F = m g cos(theta0).
  EXPECT_NEAR(c.yp[slot_index(form, "vx")], -std::sin(theta0) * g * std::cos(theta0), 1e-8);
  EXPECT_NEAR(c.yp[slot_index(form, "x")], 0.0, 1e-12);
}

TEST(InitialProblem, NamesOfUnknownsAndEquations) {
  analysis::DaeForm form = testing::analyzed_example("examples/electrical/series_rlc.yaml");
  InitialProblem problem(form, 0.0);
  const int n = static_cast<int>(form.slots.size());
  EXPECT_EQ(problem.unknown_name(0), form.slots[0].name);
  int states = 0;
  for (const auto& s : form.slots) states += s.differential;
  ASSERT_EQ(problem.size(), n + states);
  std::string derivative = problem.unknown_name(n);
  EXPECT_EQ(derivative.rfind("der(", 0), 0u) << derivative;
  EXPECT_EQ(problem.equation_name(0), form.describe(form.residuals[0].origin));
  EXPECT_EQ(problem.equation_name(n).rfind("initial condition ", 0), 0u);
  std::vector<double> guess = problem.start_guess();
  for (int k = n; k < problem.size(); ++k) EXPECT_EQ(guess[k], 0.0);  // y' starts at 0
}

}  // namespace
}  // namespace causeway::compile
