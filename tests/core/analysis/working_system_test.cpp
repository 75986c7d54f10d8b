// Tests of core/analysis/working_system.cpp: the system the analysis passes
// share, with derivative variables in place of der().
#include "core/analysis/working_system.hpp"

#include <gtest/gtest.h>

#include "core/common/error.hpp"
#include "core/symbolic/analysis.hpp"

namespace causeway::analysis {
namespace {

using symbolic::Expr;

class Working : public ::testing::Test {
 protected:
  void SetUp() override {
    p = add_parameter("p", 3.0);
    x = add_variable("x", 2.0 * p);
    y = add_variable("y", std::nullopt);
    flat.variables.back().nominal = -50.0;
    flat.equations.push_back({symbolic::der(x * y), p * y, "m", {}, "der(x*y) = p*y"});
    flat.equations.push_back({x + y, Expr(1.0), "m", {}, ""});
  }
  Expr add_parameter(const std::string& name, double value) {
    flatten::FlatParameter q;
    q.symbol = symbolic::new_symbol(name);
    q.name = name;
    q.binding = value;
    q.value = value;
    flat.parameters.push_back(q);
    return Expr::symbol(q.symbol);
  }
  Expr add_variable(const std::string& name, std::optional<Expr> start) {
    flatten::FlatVariable v;
    v.symbol = symbolic::new_symbol(name);
    v.name = name;
    v.start = start;
    flat.variables.push_back(v);
    return Expr::symbol(v.symbol);
  }
  flatten::FlatSystem flat;
  Expr p, x, y;
};

TEST_F(Working, StartsAreEvaluatedOverParameters) {
  WorkingSystem system = make_working_system(flat);
  ASSERT_GE(system.variables.size(), 2u);
  EXPECT_TRUE(system.variables[0].has_start);
  EXPECT_DOUBLE_EQ(system.variables[0].start, 6.0);
  EXPECT_FALSE(system.variables[1].has_start);
  EXPECT_DOUBLE_EQ(system.variables[1].nominal, 50.0);  // magnitude
  EXPECT_DOUBLE_EQ(system.variables[0].nominal, 1.0);   // default
}

TEST_F(Working, DerOfAnExpressionIsExpandedIntoDerivativeVariables) {
  WorkingSystem system = make_working_system(flat);
  // der(x*y) → der(x)*y + x*der(y): two derivative variables appended.
  ASSERT_EQ(system.variables.size(), 4u);
  int dx = system.variables[0].derivative, dy = system.variables[1].derivative;
  ASSERT_GE(dx, 2);
  ASSERT_GE(dy, 2);
  EXPECT_EQ(system.variables[dx].name, "der(x)");
  EXPECT_EQ(system.variables[dy].name, "der(y)");
  EXPECT_EQ(system.variables[dx].integral, 0);
  EXPECT_EQ(system.variables[dy].integral, 1);
  EXPECT_EQ(system.find(system.variables[dx].symbol), dx);
  const Expr& residual = system.equations[0].residual;
  EXPECT_FALSE(symbolic::contains_op(residual, symbolic::Op::Der));
  // Check the value at x = 2, y = 5, der(x) = 7, der(y) = 11: 7*5 + 2*11 - 3*5.
  auto value = [&](symbolic::SymbolId s) {
    if (s == x.symbol_id()) return 2.0;
    if (s == y.symbol_id()) return 5.0;
    if (s == system.variables[dx].symbol) return 7.0;
    if (s == system.variables[dy].symbol) return 11.0;
    return 3.0;  // p
  };
  EXPECT_DOUBLE_EQ(symbolic::evaluate(residual, value), 7.0 * 5 + 2.0 * 11 - 3.0 * 5);
  EXPECT_EQ(system.describe(system.equations[0]), "m: der(x*y) = p*y");
}

TEST_F(Working, IncidenceListsVariableIndicesOnceSorted) {
  WorkingSystem system = make_working_system(flat);
  std::vector<int> incidence = system.incidence(system.equations[0].residual);
  int dx = system.variables[0].derivative, dy = system.variables[1].derivative;
  std::vector<int> expected{0, 1, dx, dy};
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(incidence, expected);  // p is a parameter, not in the incidence
  EXPECT_EQ(system.incidence(system.equations[1].residual), (std::vector<int>{0, 1}));
}

TEST_F(Working, DerivativeOfIsCreatedOnceAndReused) {
  WorkingSystem system = make_working_system(flat);
  int dx = system.derivative_of(0);
  EXPECT_EQ(system.derivative_of(0), dx);
  std::size_t before = system.variables.size();
  int ddx = system.derivative_of(dx);
  EXPECT_EQ(system.variables.size(), before + 1);
  EXPECT_EQ(system.variables[ddx].name, "der(der(x))");
  EXPECT_EQ(system.variables[ddx].integral, dx);
}

TEST_F(Working, ReplaceDerivativesLeavesDerFreeExpressionsAlone) {
  WorkingSystem system = make_working_system(flat);
  Expr e = x + 2.0 * y;
  EXPECT_TRUE(replace_derivatives(system, e).same(e));
  Expr d = replace_derivatives(system, symbolic::der(x) - p);
  EXPECT_TRUE(d.same(Expr::symbol(system.variables[system.variables[0].derivative].symbol) - p));
}

TEST_F(Working, ValueOfParametersRejectsUnknowns) {
  WorkingSystem system = make_working_system(flat);
  EXPECT_DOUBLE_EQ(system.value_of_parameters(p * p + 1.0), 10.0);
  EXPECT_THROW(system.value_of_parameters(p + x), ModelError);
}

}  // namespace
}  // namespace causeway::analysis
