// ConsistentRestart: Newton on (y_a, y'_d), the algebraic derivatives from
// d/dt F = 0, the first step from y'', and the record of the model at a point.
#include "core/solve/consistent_restart.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dense_pattern.hpp"

namespace causeway::solve {
namespace {

using testing::dense_pattern;

constexpr double kRtol = 1e-6, kAtol = 1e-6;

// A capacitor charged from a source e(t) through a resistor Ron, with the
// current i algebraic and the voltage v a state, plus an optional cubic term
// (nonlinear resistor) and a switch that opens the circuit:
//   0 = e(t) - v - Ron (i + cubic i^3)   (closed)    0 = i   (open)
//   0 = C v' - i
// Consistent at (t, v): i from the first equation, v' = i/C; along the
// solution i' = (e'(t) - v')/(Ron (1 + 3 cubic i^2)), v'' = i'/C.
class ChargingCapacitor : public DaeProblem {
 public:
  double E = 10, omega = 0, Ron = 2, C = 1e-3, cubic = 0;
  bool closed = true;

  int size() const override { return 2; }
  const SparsityPattern& jacobian_pattern() const override { return pattern_; }
  std::string unknown_name(int k) const override { return k == 0 ? "i" : "v"; }
  std::vector<double> differential_ids() const override { return {0, 1}; }
  double e(double t) const { return omega == 0 ? E : E * std::sin(omega * t); }
  double de(double t) const { return omega == 0 ? 0 : E * omega * std::cos(omega * t); }
  bool residual(double t, const double* y, const double* yp, double* r) override {
    r[0] = closed ? e(t) - y[1] - Ron * (y[0] + cubic * y[0] * y[0] * y[0]) : y[0];
    r[1] = C * yp[1] - y[0];
    return true;
  }
  bool jacobian(double, const double* y, const double*, double cj, double* values) override {
    values[0] = closed ? -Ron * (1 + 3 * cubic * y[0] * y[0]) : 1;  // column i
    values[1] = -1;
    values[2] = closed ? -1 : 0;  // column v
    values[3] = C * cj;
    return true;
  }

 private:
  SparsityPattern pattern_ = dense_pattern(2);
};

ConsistentRestart make_restart(DaeProblem& problem) {
  return ConsistentRestart(problem, kRtol, std::vector<double>(problem.size(), kAtol));
}

TEST(ConsistentRestart, LinearModelIsConsistentAfterOneNewtonStep) {
  ChargingCapacitor problem;
  ConsistentRestart restart = make_restart(problem);
  double y[2] = {0, 4}, yp[2] = {123, 456};  // i and v' stale, v kept
  ASSERT_TRUE(restart.make_consistent(0.5, y, yp, 1e-3));
  EXPECT_NEAR(y[0], (10.0 - 4.0) / 2.0, 1e-12);  // i = (E - v)/Ron
  EXPECT_EQ(y[1], 4.0);                          // the state is kept
  EXPECT_NEAR(yp[1], 3.0 / 1e-3, 1e-12 * 3e3);   // v' = i/C
  EXPECT_EQ(yp[0], 123.0);                       // not F's business
  // Two residual evaluations: one step and the one that confirms it.
  EXPECT_EQ(restart.residual_evaluations(), 2);
}

TEST(ConsistentRestart, AlgebraicDerivativeAndFirstStepFollowFromTheTimeDerivative) {
  ChargingCapacitor problem;
  problem.omega = 2 * std::numbers::pi * 50;
  ConsistentRestart restart = make_restart(problem);
  const double t = 1e-3, h = 1e-4;
  double y[2] = {0, 1}, yp[2] = {0, 0};
  ASSERT_TRUE(restart.make_consistent(t, y, yp, h));
  const double i = (problem.e(t) - 1) / problem.Ron;
  EXPECT_NEAR(y[0], i, 1e-12);
  const double first_step = restart.algebraic_derivatives(t, y, yp, h);
  const double di = (problem.de(t) - yp[1]) / problem.Ron;  // i' = (e' - v')/Ron
  EXPECT_NEAR(yp[0], di, 1e-6 * std::abs(di));
  // h0 = fraction * sqrt(2/||y''||), v'' = i'/C in IDA's weighted RMS norm over both unknowns.
  const double weighted = di / problem.C / (kRtol * 1.0 + kAtol);
  const double expected =
      ConsistentRestart::kFirstStepFraction * std::sqrt(2.0 / std::sqrt(weighted * weighted / 2));
  EXPECT_NEAR(first_step, std::min(h, expected), 1e-5 * expected);
}

TEST(ConsistentRestart, NonlinearAlgebraicEquationConverges) {
  ChargingCapacitor problem;
  problem.E = 2;
  problem.Ron = 1;
  problem.cubic = 1;  // 0 = 2 - v - (i + i^3): i = 1 at v = 0
  ConsistentRestart restart = make_restart(problem);
  double y[2] = {0, 0}, yp[2] = {0, 0};
  ASSERT_TRUE(restart.make_consistent(0, y, yp, 1e-3));
  EXPECT_NEAR(y[0], 1.0, 1e-6);
  EXPECT_NEAR(yp[1], y[0] / problem.C, 1e-12 * 1e3);
}

// v is a state that the model fixes directly (0 = v - E, C v' = i): index 2,
// K = [dF/di | dF/dv'] = [[0, 0], [-1, C]] is singular.
class FixedState : public ChargingCapacitor {
 public:
  bool residual(double, const double* y, const double* yp, double* r) override {
    r[0] = y[1] - E;
    r[1] = C * yp[1] - y[0];
    return true;
  }
  bool jacobian(double, const double*, const double*, double cj, double* values) override {
    values[0] = 0;
    values[1] = -1;
    values[2] = 1;
    values[3] = C * cj;
    return true;
  }
};

TEST(ConsistentRestart, SingularSystemLeavesTheValuesForTheFallback) {
  FixedState problem;
  ConsistentRestart restart = make_restart(problem);
  double y[2] = {1, 2}, yp[2] = {3, 4};
  EXPECT_FALSE(restart.make_consistent(0, y, yp, 1e-3));
  EXPECT_EQ(y[0], 1.0);
  EXPECT_EQ(y[1], 2.0);
  EXPECT_EQ(yp[0], 3.0);
  EXPECT_EQ(yp[1], 4.0);
  EXPECT_EQ(restart.algebraic_derivatives(0, y, yp, 1e-3), 0.0);
  EXPECT_EQ(yp[0], 3.0);
}

TEST(ConsistentRestart, ModelChangedSeesASwitchingButNotANoOp) {
  ChargingCapacitor problem;
  ConsistentRestart restart = make_restart(problem);
  // At i = 0 the residual is the same open or closed only if e = v: take v = E.
  const double y[2] = {0, 10}, yp[2] = {0, 0}, h = 1e-3;
  restart.record_model(0, y, yp, h);
  EXPECT_FALSE(restart.model_changed(0, y, yp, h));
  problem.closed = false;  // same residual (0 = 0), other Jacobian
  EXPECT_TRUE(restart.model_changed(0, y, yp, h));
  problem.closed = true;
  EXPECT_FALSE(restart.model_changed(0, y, yp, h));
  problem.E = 11;  // other residual
  EXPECT_TRUE(restart.model_changed(0, y, yp, h));
}

TEST(ConsistentRestart, ModelChangedSeesATimeFunctionThatOnlyAgreesAtTheEvent) {
  // E sin(omega t) and 0 agree at t = 0, residual and Jacobian: only the
  // residual a little later tells them apart (a table breakpoint: the same
  // value, another slope).
  ChargingCapacitor problem;
  problem.E = 0;
  ConsistentRestart restart = make_restart(problem);
  const double y[2] = {0, 0}, yp[2] = {0, 0}, h = 1e-3;
  restart.record_model(0, y, yp, h);
  problem.E = 10;
  problem.omega = 100;
  EXPECT_TRUE(restart.model_changed(0, y, yp, h));
}

}  // namespace
}  // namespace causeway::solve
