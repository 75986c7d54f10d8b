// Interpolation tables: values against hand calculation, derivatives against
// finite differences, the interpolants' defining properties (Akima exact on
// lines, monotone schemes without overshoot, bilinear exact on bilinear
// functions), extrapolation, breakpoints, and symbolic differentiation.
#include "core/symbolic/interpolation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/common/error.hpp"
#include "core/symbolic/analysis.hpp"
#include "core/symbolic/differentiate.hpp"

namespace causeway::symbolic {
namespace {

Table1D table(std::vector<double> x, std::vector<double> y, Smoothness s = Smoothness::LinearSegments,
              Extrapolation e = Extrapolation::LastTwoPoints) {
  return Table1D(std::move(x), std::move(y), s, e, "test");
}

double at(const Table1D& t, double u, int order = 0) { return t.value(u, Table1D::kSearch, order); }

TEST(Table1D, LinearSegmentsInterpolateBetweenRows) {
  Table1D t = table({0, 1, 3}, {0, 2, 1});
  EXPECT_DOUBLE_EQ(at(t, 0.5), 1.0);
  EXPECT_DOUBLE_EQ(at(t, 2.0), 1.5);
  EXPECT_DOUBLE_EQ(at(t, 0.5, 1), 2.0);
  EXPECT_DOUBLE_EQ(at(t, 2.0, 1), -0.5);
  EXPECT_DOUBLE_EQ(at(t, 2.0, 2), 0.0);
}

TEST(Table1D, ExtrapolationChoices) {
  Table1D last_two = table({0, 1, 3}, {0, 2, 1});
  EXPECT_DOUBLE_EQ(at(last_two, 5.0), 0.0);   // 1 - 0.5*2
  EXPECT_DOUBLE_EQ(at(last_two, -1.0), -2.0);  // 0 - 2*1
  Table1D hold = table({0, 1, 3}, {0, 2, 1}, Smoothness::LinearSegments, Extrapolation::HoldLastPoint);
  EXPECT_DOUBLE_EQ(at(hold, 5.0), 1.0);
  EXPECT_DOUBLE_EQ(at(hold, -1.0), 0.0);
  EXPECT_DOUBLE_EQ(at(hold, 5.0, 1), 0.0);
  Table1D none = table({0, 1, 3}, {0, 2, 1}, Smoothness::LinearSegments, Extrapolation::NoExtrapolation);
  EXPECT_TRUE(std::isnan(at(none, 3.5)));
  EXPECT_DOUBLE_EQ(at(none, 3.0), 1.0);
  Table1D periodic = table({0, 1, 3}, {0, 2, 0}, Smoothness::LinearSegments, Extrapolation::Periodic);
  EXPECT_DOUBLE_EQ(at(periodic, 3.5), 1.0);   // = value at 0.5
  EXPECT_DOUBLE_EQ(at(periodic, -2.0), 2.0);  // = value at -2 + 3 = 1
}

TEST(Table1D, ConstantSegmentsHoldTheLeftRow) {
  Table1D t = table({0, 1, 2}, {5, 7, 9}, Smoothness::ConstantSegments);
  EXPECT_DOUBLE_EQ(at(t, 0.99), 5.0);
  EXPECT_DOUBLE_EQ(at(t, 1.0), 7.0);  // right-continuous
  EXPECT_DOUBLE_EQ(at(t, 1.5, 1), 0.0);
}

TEST(Table1D, ARepeatedAbscissaIsAJump) {
  Table1D t = table({0, 1, 1, 2}, {0, 1, 5, 6});
  EXPECT_DOUBLE_EQ(at(t, 0.999), 0.999);
  EXPECT_DOUBLE_EQ(at(t, 1.0), 5.0);
  EXPECT_DOUBLE_EQ(at(t, 1.5), 5.5);
  EXPECT_THROW(table({0, 1, 1, 1}, {0, 1, 2, 3}), ModelError);
  EXPECT_THROW(table({0, 2, 1}, {0, 1, 2}), ModelError);
}

TEST(Table1D, AHeldSegmentExtrapolatesItsOwnLine) {
  Table1D t = table({0, 1, 3}, {0, 2, 1});
  double first = t.segment(0.5);
  EXPECT_DOUBLE_EQ(t.value(1.5, first, 0), 3.0);  // the first segment's line beyond its end
  EXPECT_DOUBLE_EQ(t.value(1.5, Table1D::kSearch, 0), 1.75);
}

TEST(Table1D, SmoothSchemesHaveTheirDerivativesAndContinuity) {
  std::vector<double> x{0, 0.5, 1.5, 2, 3.5, 4}, y{0, 0.3, 1.8, 1.9, 3.0, 3.2};
  for (Smoothness s : {Smoothness::ContinuousDerivative, Smoothness::MonotoneContinuousDerivative1,
                       Smoothness::MonotoneContinuousDerivative2, Smoothness::ModifiedContinuousDerivative}) {
    Table1D t = table(x, y, s);
    for (std::size_t k = 0; k < x.size(); ++k) EXPECT_NEAR(at(t, x[k]), y[k], 1e-14) << static_cast<int>(s);
    for (double u : {0.2, 0.9, 1.7, 2.6, 3.8}) {
      const double h = 1e-6;
      for (int order = 0; order < 3; ++order) {
        double fd = (at(t, u + h, order) - at(t, u - h, order)) / (2 * h);
        EXPECT_NEAR(at(t, u, order + 1), fd, 1e-5 * (1 + std::abs(fd))) << "order " << order << " at " << u;
      }
    }
    // The first derivative is continuous across interior points.
    for (std::size_t k = 1; k + 1 < x.size(); ++k)
      EXPECT_NEAR(at(t, x[k] - 1e-9, 1), at(t, x[k] + 1e-9, 1), 1e-6) << static_cast<int>(s);
  }
}

TEST(Table1D, AkimaIsExactOnAStraightLine) {
  Table1D t = table({0, 1, 2.5, 3, 5}, {1, 3, 6, 7, 11}, Smoothness::ContinuousDerivative);
  for (double u : {0.3, 1.7, 2.9, 4.1}) EXPECT_NEAR(at(t, u), 1 + 2 * u, 1e-13);
}

TEST(Table1D, MonotoneSchemesDoNotOvershootMonotoneData) {
  std::vector<double> x{0, 1, 2, 3, 4, 5}, y{0, 0, 0, 1, 1, 1};  // a step: Akima-like schemes overshoot it
  for (Smoothness s : {Smoothness::MonotoneContinuousDerivative1, Smoothness::MonotoneContinuousDerivative2}) {
    Table1D t = table(x, y, s);
    double previous = -1;
    for (double u = 0; u <= 5; u += 0.01) {
      double v = at(t, u);
      EXPECT_GE(v, -1e-15);
      EXPECT_LE(v, 1 + 1e-15);
      EXPECT_GE(v, previous - 1e-15);
      previous = v;
    }
  }
}

TEST(Table1D, BreakpointsAheadOfAnArgument) {
  Table1D t = table({0, 1, 1, 3}, {0, 1, 2, 3});
  EXPECT_DOUBLE_EQ(t.next_breakpoint(-1, false), 0.0);
  EXPECT_DOUBLE_EQ(t.next_breakpoint(0, false), 1.0);
  EXPECT_DOUBLE_EQ(t.next_breakpoint(1, false), 3.0);
  EXPECT_TRUE(std::isinf(t.next_breakpoint(3, false)));
  EXPECT_DOUBLE_EQ(t.next_breakpoint(-1, true), 1.0);  // only the jump
  Table1D periodic = table({0, 1, 2}, {0, 1, 0}, Smoothness::LinearSegments, Extrapolation::Periodic);
  EXPECT_DOUBLE_EQ(periodic.next_breakpoint(2.0, false), 3.0);
  EXPECT_DOUBLE_EQ(periodic.next_breakpoint(3.5, false), 4.0);
  EXPECT_DOUBLE_EQ(periodic.next_breakpoint(-0.5, false), 0.0);
}

TEST(Table2D, BilinearIsExactOnBilinearFunctions) {
  auto f = [](double a, double b) { return 1 + 2 * a - 3 * b + 0.5 * a * b; };
  std::vector<double> g1{0, 1, 3}, g2{-1, 0, 2, 5}, z;
  for (double a : g1)
    for (double b : g2) z.push_back(f(a, b));
  Table2D t(g1, g2, z, Smoothness::LinearSegments, Extrapolation::LastTwoPoints, "grid");
  for (double a : {0.2, 1.5, 2.9, 4.0})
    for (double b : {-0.5, 1.0, 4.5, 6.0}) {
      EXPECT_NEAR(t.value(a, b, 0, 0), f(a, b), 1e-12);
      EXPECT_NEAR(t.value(a, b, 1, 0), 2 + 0.5 * b, 1e-12);
      EXPECT_NEAR(t.value(a, b, 0, 1), -3 + 0.5 * a, 1e-12);
      EXPECT_NEAR(t.value(a, b, 1, 1), 0.5, 1e-12);
    }
  Table2D hold(g1, g2, z, Smoothness::LinearSegments, Extrapolation::HoldLastPoint, "grid");
  EXPECT_NEAR(hold.value(5.0, 0.0, 0, 0), f(3, 0), 1e-12);
  EXPECT_DOUBLE_EQ(hold.value(5.0, 0.0, 1, 0), 0.0);
}

TEST(TableNodes, FoldDifferentiateAndEvaluate) {
  int id = register_table(table({0, 1, 3}, {0, 2, 1}));
  EXPECT_TRUE(table_lookup(id, Expr(0.5)).is_constant(1.0));
  Expr x = Expr::symbol(new_symbol("x"));
  Expr y = table_lookup(id, 2.0 * x);
  Expr dy = differentiate(y, x.symbol_id());
  auto with_x = [&](double v) { return [v](SymbolId) { return v; }; };
  EXPECT_DOUBLE_EQ(evaluate(y, with_x(1.0)), 1.5);
  EXPECT_DOUBLE_EQ(evaluate(dy, with_x(1.0)), -1.0);  // 2 * (-0.5)
  // Rebuilding a changed node keeps its table (substitute goes through with_args).
  Expr z = Expr::symbol(new_symbol("z"));
  Expr moved = substitute(y, {{x.symbol_id(), z}});
  EXPECT_DOUBLE_EQ(evaluate(moved, with_x(0.25)), 1.0);
  int grid = register_table(Table2D({0, 1}, {0, 1}, {0, 1, 2, 3}, Smoothness::LinearSegments,
                                    Extrapolation::LastTwoPoints, "g"));
  Expr w = table_lookup_2d(grid, x, x * x);
  // z(u1, u2) = 2 u1 + u2 on this grid, so w = 2x + x^2 and dw/dx = 2 + 2x.
  EXPECT_DOUBLE_EQ(evaluate(differentiate(w, x.symbol_id()), with_x(0.5)), 3.0);
}

}  // namespace
}  // namespace causeway::symbolic
