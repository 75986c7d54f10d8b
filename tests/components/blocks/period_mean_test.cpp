// Blocks.Math.Mean, RootMeanSquare and Harmonic: their equations
// (ComponentHarness), and netlists/period_means.yaml end to end against the
// means, rms values and phases of sines by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/components/blocks/simulation.hpp"
#include "tests/components/component_harness.hpp"

namespace causeway::components::testing {
namespace {

TEST(Mean, IntegratesTheInputAndOutputsTheLastSampledMean) {
  ComponentHarness h("Blocks.Math.Mean");
  EXPECT_EQ(h.parameter("f").unit, "Hz");
  EXPECT_EQ(h.equations().size(), 2u);    // der(x) = u, y = y_last
  EXPECT_EQ(h.when_equation_count(), 1);  // y_last, at sample(t0 + 1/f, 1/f)
  h.set("u", 0.7);
  h.set("der(x)", 0.7);
  h.set("y_last", 2.5);
  h.set("y", 2.5);
  EXPECT_EQ(h.max_residual(), 0.0);
  h.set("y", 2.0);  // y follows y_last only
  EXPECT_DOUBLE_EQ(h.max_residual(), 0.5);
}

TEST(Harmonic, GivesRmsAndAngleOfTheSampledPhasor) {
  ComponentHarness h("Blocks.Math.Harmonic");
  EXPECT_EQ(h.when_equation_count(), 2);  // yCos, ySin
  EXPECT_EQ(h.component().find_child("y_arg")->find_variable("")->unit, "rad");
  h.set("yCos", 1.0);
  h.set("ySin", -std::sqrt(3.0));
  h.set("y_rms", 2.0);
  h.set("y_arg", -std::numbers::pi / 3);
  h.set("u", 0.0);
  h.set("der(xCos)", 0.0);
  h.set("der(xSin)", 0.0);
  EXPECT_LT(h.max_residual(), 1e-15);
  h.set("useConjugateComplex", 1.0);  // conjugate: the angle changes sign
  EXPECT_NEAR(h.max_residual(), 2 * std::numbers::pi / 3, 1e-15);
  h.set("y_arg", std::numbers::pi / 3);
  EXPECT_LT(h.max_residual(), 1e-15);
}

class PeriodMeans : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    table_ =
        new e2e::CsvTable(simulate_netlist("tests/components/blocks/netlists/period_means.yaml"));
  }
  static void TearDownTestSuite() { delete table_; }
  // Checks `name` at every row: `first` during the first period of 1/f = 20 ms
  // (MSL's y_last starts at 0), then `value`.
  static void expect_after_first_period(const std::string& name, double first, double value,
                                        double tolerance) {
    int checked = 0;
    for (std::size_t r = 0; r < table_->row_count(); ++r) {
      const double t = table_->time(r);
      EXPECT_NEAR(table_->value(r, name), t < 0.02 ? first : value, tolerance)
          << name << " at " << t;
      ++checked;
    }
    EXPECT_GT(checked, 140);
  }
  static e2e::CsvTable* table_;
};
e2e::CsvTable* PeriodMeans::table_ = nullptr;

TEST_F(PeriodMeans, MeanOfASinePlusOffsetIsTheOffsetAfterOnePeriod) {
  expect_after_first_period("mean.y", 0.0, 1.0, 1e-8);        // 1 + 2*sin
  expect_after_first_period("unclipped.y", 0.0, -1.0, 1e-8);  // -1 + 2*sin
  // yGreaterOrEqualZero = true: the negative mean is clipped to exactly 0.
  expect_after_first_period("clipped.y", 0.0, 0.0, 0.0);
}

TEST_F(PeriodMeans, RootMeanSquareOfASineIsItsAmplitudeOverSqrt2) {
  expect_after_first_period("rms.y", 0.0, 3.0 / std::numbers::sqrt2, 1e-8);  // 2.1213203
}

TEST_F(PeriodMeans, HarmonicSeparatesTheOrdersWithMslsPhaseConvention) {
  // u = 5*sin(w*t) + 2*sin(3*w*t + 0.6), w = 2*pi*50. MSL: the harmonic is
  // sqrt(2)*y_rms*cos(k*w*t - y_arg), so A*sin(k*w*t + phi) = A*cos(k*w*t - (pi/2 - phi))
  // gives y_rms = A/sqrt(2), y_arg = pi/2 - phi.
  expect_after_first_period("third.y_rms", 0.0, 2.0 / std::numbers::sqrt2, 1e-7);   // 1.4142136
  expect_after_first_period("third.y_arg", 0.0, std::numbers::pi / 2 - 0.6, 1e-7);  // 0.9707963
  expect_after_first_period("first.y_rms", 0.0, 5.0 / std::numbers::sqrt2, 1e-7);   // 3.5355339
  expect_after_first_period("first.y_arg", 0.0, std::numbers::pi / 2, 1e-7);
}

TEST_F(PeriodMeans, OutputsAreHeldAndTheIntegratorIsResetEachPeriod) {
  // The mean of u = t over each 40 ms period: 0 during the first, then
  // 25*integral(t, 0, 0.04) = 0.02, then 25*integral(t, 0.04, 0.08) = 0.06
  // (0.08 if reinit(x, 0) did not reset the integral).
  for (double t : {0.0007, 0.0392}) EXPECT_EQ(table_->value_at(t, "rampMean.y"), 0.0) << t;
  for (double t : {0.0406, 0.0595, 0.0798})
    EXPECT_NEAR(table_->value_at(t, "rampMean.y"), 0.02, 1e-9) << t;
  for (double t : {0.0805, 0.1}) EXPECT_NEAR(table_->value_at(t, "rampMean.y"), 0.06, 1e-9) << t;
  // Held between updates: the same number all through a period.
  EXPECT_EQ(table_->value_at(0.0210, "rms.y"), table_->value_at(0.0392, "rms.y"));
  // The integrator restarts at each period: mean.x = integral of 1 + 2*sin since the last one.
  const double w = 2 * std::numbers::pi * 50, t = 0.0294, since = t - 0.02;
  const double x = since + 2 * (1 - std::cos(w * since)) / w;
  EXPECT_NEAR(table_->value_at(t, "mean.x"), x, 1e-8);
}

TEST(TrapezoidAnalysisExample, MeanRmsAndHarmonicsMatchTheTrapezoidsFourierSeries) {
  // examples/blocks/trapezoid_analysis.yaml: A = 2, rising = falling = 2 ms,
  // width 6 ms, T = 20 ms, centred at t_c = 5.05 ms: a rectangle of 8 ms
  // convolved with one of 2 ms, so a_n = 2*A*0.4*sinc(0.4*n)*sinc(0.1*n).
  const e2e::CsvTable t = simulate_netlist("examples/blocks/trapezoid_analysis.yaml");
  const double pi = std::numbers::pi, w = 2 * pi * 50, t_c = 5.05e-3;
  auto sinc = [pi](double x) { return std::sin(pi * x) / (pi * x); };
  auto a = [&](int n) { return 2 * 2 * 0.4 * sinc(0.4 * n) * sinc(0.1 * n); };
  const double third_arg = 3 * w * t_c - 2 * pi + pi;  // a_3 < 0 adds pi
  ASSERT_LT(a(3), 0.0);
  int rows = 0;
  for (std::size_t r = 0; r < t.row_count(); ++r) {
    if (t.time(r) < 0.02) {
      EXPECT_EQ(t.value(r, "mean.y"), 0.0);
      continue;
    }
    ++rows;
    EXPECT_NEAR(t.value(r, "mean.y"), 0.8, 1e-7);
    EXPECT_NEAR(t.value(r, "rms.y"), std::sqrt(4 * (6 + 4.0 / 3) / 20), 1e-7);  // 1.2110601
    EXPECT_NEAR(t.value(r, "first.y_rms"), a(1) / std::numbers::sqrt2, 1e-7);   // 0.8422363
    EXPECT_NEAR(t.value(r, "first.y_arg"), w * t_c, 1e-7);                      // 1.5865043
    EXPECT_NEAR(t.value(r, "third.y_rms"), -a(3) / std::numbers::sqrt2, 1e-7);  // 0.1514185
    EXPECT_NEAR(t.value(r, "third.y_arg"), third_arg, 1e-6);                    // 1.6179197
  }
  EXPECT_GT(rows, 110);
}

}  // namespace
}  // namespace causeway::components::testing
