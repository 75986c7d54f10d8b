// Tests of core/symbolic/differentiate.cpp: d/dx of every elementary function
// against central finite differences, the total time derivative, gradient()
// against differentiate(), and solve_linear.
#include "core/symbolic/differentiate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <set>
#include <stdexcept>

#include "core/symbolic/analysis.hpp"

namespace causeway::symbolic {
namespace {

using Builder = std::function<Expr(const Expr&)>;

// Central difference of e in symbol s at the point where every symbol has
// `point[s]`; step scaled to the argument, error O(h^2) + O(eps/h) ~ 1e-10.
double central_difference(const Expr& e, SymbolId s, std::unordered_map<SymbolId, double> point) {
  double x0 = point.at(s);
  double h = 1e-5 * std::max(1.0, std::abs(x0));
  auto at = [&](double x) {
    point[s] = x;
    return evaluate(e, [&](SymbolId id) { return point.at(id); });
  };
  return (at(x0 + h) - at(x0 - h)) / (2 * h);
}

double value_at(const Expr& e, const std::unordered_map<SymbolId, double>& point) {
  return evaluate(e, [&](SymbolId id) { return point.at(id); });
}

void expect_relative_near(double actual, double expected, double tolerance,
                          const std::string& what) {
  double scale = std::max(1.0, std::abs(expected));
  EXPECT_LE(std::abs(actual - expected), tolerance * scale)
      << what << ": symbolic " << actual << ", finite difference " << expected;
}

struct UnaryCase {
  const char* name;
  Builder f;
  std::vector<double> points;
};

TEST(Differentiate, EveryElementaryFunctionMatchesCentralDifferences) {
  SymbolId xs = new_symbol("x");
  Expr x = Expr::symbol(xs);
  const std::vector<UnaryCase> cases = {
      {"neg", [](const Expr& a) { return -a; }, {-2.0, 0.3, 5.0}},
      {"sin", [](const Expr& a) { return sin(a); }, {-2.0, 0.3, 5.0}},
      {"cos", [](const Expr& a) { return cos(a); }, {-2.0, 0.3, 5.0}},
      {"tan", [](const Expr& a) { return tan(a); }, {-1.2, 0.3, 1.0}},
      {"asin", [](const Expr& a) { return asin(a); }, {-0.8, 0.1, 0.6}},
      {"acos", [](const Expr& a) { return acos(a); }, {-0.8, 0.1, 0.6}},
      {"atan", [](const Expr& a) { return atan(a); }, {-3.0, 0.1, 7.0}},
      {"sinh", [](const Expr& a) { return sinh(a); }, {-2.0, 0.3, 3.0}},
      {"cosh", [](const Expr& a) { return cosh(a); }, {-2.0, 0.3, 3.0}},
      {"tanh", [](const Expr& a) { return tanh(a); }, {-2.0, 0.3, 1.5}},
      {"exp", [](const Expr& a) { return exp(a); }, {-2.0, 0.3, 4.0}},
      {"log", [](const Expr& a) { return log(a); }, {0.01, 0.7, 40.0}},
      {"log10", [](const Expr& a) { return log10(a); }, {0.01, 0.7, 40.0}},
      {"sqrt", [](const Expr& a) { return sqrt(a); }, {0.01, 0.7, 40.0}},
      {"abs", [](const Expr& a) { return abs(a); }, {-2.0, 0.3, 5.0}},
      {"sign", [](const Expr& a) { return sign(a); }, {-2.0, 0.3, 5.0}},
      {"floor", [](const Expr& a) { return Expr::create(Op::Floor, {a}); }, {-2.5, 0.3, 5.5}},
      {"ceil", [](const Expr& a) { return Expr::create(Op::Ceil, {a}); }, {-2.5, 0.3, 5.5}},
      {"pow const", [](const Expr& a) { return pow(a, 3.0); }, {-2.0, 0.3, 5.0}},
      {"pow real", [](const Expr& a) { return pow(a, 0.37); }, {0.2, 1.0, 5.0}},
      {"const pow", [](const Expr& a) { return pow(2.0, a); }, {-2.0, 0.3, 5.0}},
      {"self pow", [](const Expr& a) { return pow(a, a); }, {0.2, 1.0, 3.0}},
      {"inverse", [](const Expr& a) { return 1.0 / a; }, {-2.0, 0.3, 5.0}},
      {"noEvent", [](const Expr& a) { return no_event(a * a); }, {-2.0, 0.3, 5.0}},
  };
  for (const auto& c : cases) {
    Expr e = c.f(x);
    Expr d = differentiate(e, xs);
    for (double p : c.points) {
      std::unordered_map<SymbolId, double> point{{xs, p}};
      expect_relative_near(value_at(d, point), central_difference(e, xs, point), 1e-6,
                           std::string(c.name) + " at " + std::to_string(p));
    }
  }
}

TEST(Differentiate, FunctionsOfTwoArgumentsInBothArguments) {
  SymbolId xs = new_symbol("x"), ys = new_symbol("y");
  Expr x = Expr::symbol(xs), y = Expr::symbol(ys);
  const std::vector<std::pair<const char*, Expr>> cases = {
      {"x*y", x * y},
      {"x/y", x / y},
      {"x - y", x - y},
      {"x^y", pow(x, y)},
      {"atan2", atan2(y, x)},
      {"min", min(x * x, y)},
      {"max", max(x * x, y)},
      {"mod", Expr::create(Op::Mod, {x, y})},
      {"rem", Expr::create(Op::Rem, {x, y})},
      {"if", if_then_else(greater(x, y), sin(x) * y, x * y * y)},
      {"smooth", Expr::create(Op::Smooth, {Expr(1.0), x * exp(y)})},
  };
  // Points away from ties and jumps (min/max/mod/rem/if).
  const std::vector<std::pair<double, double>> points = {{1.7, 0.6}, {0.4, 2.3}, {-2.2, 0.9}};
  for (const auto& [name, e] : cases) {
    for (auto [px, py] : points) {
      std::unordered_map<SymbolId, double> point{{xs, px}, {ys, py}};
      for (SymbolId s : {xs, ys}) {
        if (std::string(name) == "x^y" && px < 0) continue;  // outside the real domain
        expect_relative_near(value_at(differentiate(e, s), point), central_difference(e, s, point),
                             1e-6,
                             std::string(name) + " d/d" + symbol_name(s) + " at (" +
                                 std::to_string(px) + ", " + std::to_string(py) + ")");
      }
    }
  }
}

TEST(Differentiate, RelationsAndDiscreteOperationsHaveZeroDerivative) {
  SymbolId xs = new_symbol("x");
  Expr x = Expr::symbol(xs);
  EXPECT_TRUE(differentiate(less(x, 1.0), xs).is_constant(0.0));
  EXPECT_TRUE(differentiate(pre(x), xs).is_constant(0.0));
  EXPECT_TRUE(differentiate(sign(x) * 3.0, xs).is_constant(0.0));
  // Only the branches are differentiated: d/dx (if x > 0 then 2x else 5) = if x > 0 then 2 else 0.
  Expr d = differentiate(if_then_else(greater(x, 0.0), 2.0 * x, 5.0), xs);
  EXPECT_TRUE(d.same(if_then_else(greater(x, 0.0), 2.0, 0.0)));
  // Other symbols are constants.
  EXPECT_TRUE(differentiate(Expr::symbol(new_symbol("p")) * 4.0, xs).is_constant(0.0));
}

TEST(Differentiate, DerMustBeReplacedFirst) {
  SymbolId xs = new_symbol("x");
  EXPECT_THROW(differentiate(der(Expr::symbol(xs)), xs), std::logic_error);
}

TEST(DifferentiateTime, ChainRuleWithADerivativeMap) {
  SymbolId xs = new_symbol("x"), ys = new_symbol("y"), ps = new_symbol("p");
  SymbolId dxs = new_symbol("der(x)"), dys = new_symbol("der(y)");
  Expr x = Expr::symbol(xs), y = Expr::symbol(ys), p = Expr::symbol(ps);
  Expr dx = Expr::symbol(dxs), dy = Expr::symbol(dys);
  auto derivative_of = [&](SymbolId s) -> Expr {
    if (s == xs) return dx;
    if (s == ys) return dy;
    return 0.0;  // a parameter
  };
  // x^2 + y^2 = L^2 → 2 x dx + 2 y dy (the pendulum constraint, differentiated).
  Expr constraint = x * x + y * y - p * p;
  Expr d = differentiate_time(constraint, derivative_of);
  EXPECT_TRUE(symbols_of(d).size() == 4u);
  EXPECT_FALSE(depends_on(d, ps));
  std::unordered_map<SymbolId, double> point{
      {xs, 0.3}, {ys, -0.8}, {dxs, 1.5}, {dys, 0.25}, {ps, 2.0}};
  EXPECT_NEAR(value_at(d, point), 2 * 0.3 * 1.5 + 2 * -0.8 * 0.25, 1e-14);
  // Time enters with derivative 1: d/dt (p*sin(time) + x) = p*cos(time) + der(x).
  Expr forced = p * sin(Expr::time()) + x;
  Expr df = differentiate_time(forced, derivative_of);
  double t = 0.4;
  EXPECT_NEAR(evaluate(
                  df, [&](SymbolId s) { return point.at(s); }, t),
              2.0 * std::cos(t) + 1.5, 1e-14);
  // Derivatives of derivative symbols come from the map too (a second differentiation).
  SymbolId ddxs = new_symbol("der(der(x))");
  Expr dd = differentiate_time(dx * x, [&](SymbolId s) -> Expr {
    if (s == dxs) return Expr::symbol(ddxs);
    return derivative_of(s);
  });
  EXPECT_TRUE(dd.same(Expr::symbol(ddxs) * x + dx * dx));
}

// Random compound expressions over three symbols, always defined on the test points.
Expr random_expression(std::mt19937& rng, const std::vector<Expr>& leaves, int depth) {
  std::uniform_int_distribution<int> pick(0, depth <= 0 ? 1 : 11);
  switch (pick(rng)) {
    case 0:
      return leaves[std::uniform_int_distribution<std::size_t>(0, leaves.size() - 1)(rng)];
    case 1:
      return Expr(std::uniform_real_distribution<double>(-2.0, 2.0)(rng));
    case 2:
      return random_expression(rng, leaves, depth - 1) + random_expression(rng, leaves, depth - 1);
    case 3:
      return random_expression(rng, leaves, depth - 1) - random_expression(rng, leaves, depth - 1);
    case 4:
      return random_expression(rng, leaves, depth - 1) * random_expression(rng, leaves, depth - 1);
    case 5:
      return random_expression(rng, leaves, depth - 1) /
             (2.5 + cos(random_expression(rng, leaves, depth - 1)));
    case 6:
      return sin(random_expression(rng, leaves, depth - 1));
    case 7:
      return tanh(random_expression(rng, leaves, depth - 1));
    case 8: {
      Expr a = random_expression(rng, leaves, depth - 1);
      return sqrt(1.0 + a * a);
    }
    case 9:
      return log(2.0 + sin(random_expression(rng, leaves, depth - 1)));
    case 10:
      return atan2(random_expression(rng, leaves, depth - 1),
                   1.5 + exp(-random_expression(rng, leaves, depth - 1)));
    default: {
      Expr shared = random_expression(rng, leaves, depth - 1);  // a shared subexpression
      return shared * exp(-shared * shared);
    }
  }
}

TEST(Gradient, EqualsDifferentiatePerSymbolOnRandomExpressions) {
  std::vector<SymbolId> ids{new_symbol("a"), new_symbol("b"), new_symbol("c")};
  std::vector<Expr> leaves;
  for (SymbolId s : ids) leaves.push_back(Expr::symbol(s));
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> coordinate(-1.5, 1.5);
  int nontrivial = 0;
  for (int trial = 0; trial < 200; ++trial) {
    Expr e = random_expression(rng, leaves, 5);
    auto grad = gradient(e);
    std::unordered_map<SymbolId, double> point;
    for (SymbolId s : ids) point[s] = coordinate(rng);
    // Each symbol once, only symbols e uses (a symbol whose contributions
    // cancel to 0, as in (a + b) - a, may be left out).
    std::vector<SymbolId> occurring = symbols_of(e);
    std::set<SymbolId> seen;
    for (const auto& [s, partial] : grad) {
      EXPECT_TRUE(seen.insert(s).second) << "trial " << trial << ": symbol twice";
      EXPECT_NE(std::find(occurring.begin(), occurring.end(), s), occurring.end())
          << "trial " << trial;
    }
    for (SymbolId s : ids) {
      double expected = value_at(differentiate(e, s), point);
      double actual = 0.0;
      for (const auto& [g, partial] : grad)
        if (g == s) actual = value_at(partial, point);
      expect_relative_near(actual, expected, 1e-10,
                           "trial " + std::to_string(trial) + " d/d" + symbol_name(s));
    }
    nontrivial += grad.size() >= 2 ? 1 : 0;
  }
  EXPECT_GT(nontrivial, 50);  // the generator really makes compound expressions
}

TEST(Gradient, OmitsIdenticallyZeroPartials) {
  SymbolId xs = new_symbol("x"), ys = new_symbol("y");
  Expr x = Expr::symbol(xs), y = Expr::symbol(ys);
  // x only occurs in the condition: its partial is zero everywhere.
  auto grad = gradient(if_then_else(greater(x, 0.0), 3.0 * y, y * y));
  ASSERT_EQ(grad.size(), 1u);
  EXPECT_EQ(grad[0].first, ys);
  EXPECT_TRUE(gradient(Expr(4.0)).empty());
}

TEST(SolveLinear, LinearResidualsGiveTheExactSolution) {
  SymbolId xs = new_symbol("x"), ys = new_symbol("y"), ps = new_symbol("p");
  Expr x = Expr::symbol(xs), y = Expr::symbol(ys), p = Expr::symbol(ps);
  std::unordered_map<SymbolId, double> point{{ys, 1.25}, {ps, -4.0}};
  struct Case {
    Expr residual;
    double solution;
    double coefficient;
  };
  const std::vector<Case> cases = {
      {2.0 * x + 3.0 * y - 4.0, (4.0 - 3.0 * 1.25) / 2.0, 2.0},
      {p * x - y, 1.25 / -4.0, -4.0},
      {x / 8.0 + sin(y), -std::sin(1.25) * 8.0, 1.0 / 8.0},
      {-(x - y * y), 1.25 * 1.25, -1.0},
      {y * (x + 1.0) - exp(p), std::exp(-4.0) / 1.25 - 1.0, 1.25},
  };
  for (const auto& c : cases) {
    auto solution = solve_linear(c.residual, xs);
    ASSERT_TRUE(solution.has_value());
    EXPECT_NEAR(value_at(solution->value, point), c.solution, 1e-14);
    EXPECT_NEAR(value_at(solution->coefficient, point), c.coefficient, 1e-14);
    // Substituting the solution back makes the residual vanish.
    EXPECT_NEAR(value_at(substitute(c.residual, {{xs, solution->value}}), point), 0.0, 1e-13);
    EXPECT_FALSE(depends_on(solution->value, xs));
  }
}

TEST(SolveLinear, NonlinearOrAbsentUnknownGivesNullopt) {
  SymbolId xs = new_symbol("x"), ys = new_symbol("y");
  Expr x = Expr::symbol(xs), y = Expr::symbol(ys);
  EXPECT_FALSE(solve_linear(x * x - 2.0, xs));
  EXPECT_FALSE(solve_linear(sin(x) - y, xs));
  EXPECT_FALSE(solve_linear(if_then_else(greater(x, 0.0), 1.0, 2.0) - y, xs));  // x in a condition
  EXPECT_FALSE(solve_linear(1.0 / x - 3.0, xs));  // x in a denominator
  EXPECT_FALSE(solve_linear(y / (x + 1.0), xs));
  EXPECT_FALSE(solve_linear(x * y * x, xs));
  EXPECT_FALSE(solve_linear(y - 3.0, xs));  // x does not occur
  EXPECT_FALSE(solve_linear(x - x, xs));    // folds to 0
}

}  // namespace
}  // namespace causeway::symbolic
