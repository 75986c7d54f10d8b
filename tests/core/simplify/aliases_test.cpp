// Tests of core/simplify/aliases.cpp: a = b, a = -b and a = c eliminate one
// variable each; representatives, attributes and redundant equations.
#include "core/simplify/aliases.hpp"

#include <gtest/gtest.h>

#include <map>
#include <optional>

#include "core/symbolic/analysis.hpp"

namespace causeway::simplify {
namespace {

using flatten::FlatEquation;
using flatten::FlatSystem;
using flatten::FlatVariable;
using symbolic::der;
using symbolic::Expr;

class Aliases : public ::testing::Test {
 protected:
  Expr variable(const std::string& name, std::optional<double> start = {}, bool fixed = false) {
    FlatVariable v;
    v.symbol = symbolic::new_symbol(name);
    v.name = name;
    if (start) v.start = Expr(*start);
    v.fixed = fixed;
    flat.variables.push_back(v);
    return Expr::symbol(v.symbol);
  }
  Expr parameter(const std::string& name, double value) {
    flatten::FlatParameter p;
    p.symbol = symbolic::new_symbol(name);
    p.name = name;
    p.binding = value;
    p.value = value;
    flat.parameters.push_back(p);
    values[p.symbol] = value;
    return Expr::symbol(p.symbol);
  }
  void equation(Expr lhs, Expr rhs, const std::string& text = "") {
    flat.equations.push_back({lhs, rhs, "test", {}, text});
  }
  std::vector<std::string> remaining(const SimplifiedSystem& s) {
    std::vector<std::string> names;
    for (const auto& v : s.system.variables) names.push_back(v.name);
    return names;
  }
  const FlatVariable& variable_named(const SimplifiedSystem& s, const std::string& name) {
    for (const auto& v : s.system.variables)
      if (v.name == name) return v;
    throw std::logic_error("no variable " + name);
  }
  // Value of an alias given the remaining variables' values.
  double alias_value(const SimplifiedSystem& s, const std::string& name) {
    for (const auto& a : s.aliases)
      if (a.name == name)
        return symbolic::evaluate(a.value, [&](symbolic::SymbolId id) { return values.at(id); });
    throw std::logic_error("no alias " + name);
  }
  FlatSystem flat;
  std::map<symbolic::SymbolId, double> values;
};

TEST_F(Aliases, ChainOfEqualitiesKeepsOneVariable) {
  Expr a = variable("a"), b = variable("b"), c = variable("c"), d = variable("d");
  equation(a, b);
  equation(b, c);
  equation(d, c);
  equation(der(d), -d);
  SimplifiedSystem s = eliminate_aliases(flat);
  EXPECT_EQ(remaining(s), (std::vector<std::string>{"d"}));  // d occurs under der()
  EXPECT_EQ(s.aliases.size(), 3u);
  ASSERT_EQ(s.system.equations.size(), 1u);
  EXPECT_TRUE(s.system.equations[0].lhs.same(der(d)));
  EXPECT_TRUE(s.system.equations[0].rhs.same(-d));
  values[d.symbol_id()] = 1.75;
  for (const char* name : {"a", "b", "c"}) EXPECT_DOUBLE_EQ(alias_value(s, name), 1.75) << name;
}

TEST_F(Aliases, NegatedAliasesKeepTheirSigns) {
  Expr a = variable("a"), b = variable("b"), c = variable("c");
  equation(a, -b);       // a = -b
  equation(0.0, b + c);  // c = -b  (so c = a)
  equation(der(c), 1.0 - c);
  SimplifiedSystem s = eliminate_aliases(flat);
  EXPECT_EQ(remaining(s), (std::vector<std::string>{"c"}));
  values[c.symbol_id()] = 2.0;
  EXPECT_DOUBLE_EQ(alias_value(s, "a"), 2.0);
  EXPECT_DOUBLE_EQ(alias_value(s, "b"), -2.0);
}

TEST_F(Aliases, ConstantAndParameterBindingsPropagateThroughAChain) {
  Expr p = parameter("p", 4.0);
  Expr a = variable("a"), b = variable("b"), c = variable("c"), d = variable("d"),
       e = variable("e");
  equation(a, 5.0);
  equation(b, a);
  equation(c, -b);
  equation(e, p);
  // Not an alias as written, but one after the first pass substitutes the
  // constants: d = 25 - 5*p. The passes repeat until nothing is left.
  equation(d, a * b + c * e);
  SimplifiedSystem s = eliminate_aliases(flat);
  EXPECT_TRUE(remaining(s).empty());
  EXPECT_EQ(s.aliases.size(), 5u);
  EXPECT_DOUBLE_EQ(alias_value(s, "a"), 5.0);
  EXPECT_DOUBLE_EQ(alias_value(s, "b"), 5.0);
  EXPECT_DOUBLE_EQ(alias_value(s, "c"), -5.0);
  EXPECT_DOUBLE_EQ(alias_value(s, "e"), 4.0);
  EXPECT_DOUBLE_EQ(alias_value(s, "d"), 25.0 - 20.0);
  EXPECT_TRUE(s.system.equations.empty());
  EXPECT_EQ(s.system.parameters.size(), 1u);
}

TEST_F(Aliases, DifferentiatedVariableIsTheRepresentative) {
  Expr x = variable("x"), y = variable("y");
  equation(x, y);  // x declared first, but y is the state
  equation(der(y), -y);
  SimplifiedSystem s = eliminate_aliases(flat);
  EXPECT_EQ(remaining(s), (std::vector<std::string>{"y"}));
  ASSERT_EQ(s.aliases.size(), 1u);
  EXPECT_EQ(s.aliases[0].name, "x");
  EXPECT_TRUE(s.aliases[0].value.same(y));
}

TEST_F(Aliases, DifferentiatedVariableIsTheRepresentativeWhenNegated) {
  Expr x = variable("x"), y = variable("y");
  equation(y, -x);
  equation(der(x), y);
  SimplifiedSystem s = eliminate_aliases(flat);
  EXPECT_EQ(remaining(s), (std::vector<std::string>{"x"}));
  // der(x) = y became der(x) = -x.
  ASSERT_EQ(s.system.equations.size(), 1u);
  EXPECT_TRUE(s.system.equations[0].rhs.same(-x));
}

TEST_F(Aliases, FixedStartMovesToTheRepresentativeWithTheRightSign) {
  Expr a = variable("a", 2.0, true), b = variable("b");
  equation(a, -b);
  equation(der(b), -b);
  SimplifiedSystem s = eliminate_aliases(flat);
  const FlatVariable& root = variable_named(s, "b");
  ASSERT_TRUE(root.start.has_value());
  EXPECT_DOUBLE_EQ(symbolic::evaluate(*root.start, [](symbolic::SymbolId) { return 0.0; }), -2.0);
  EXPECT_TRUE(root.fixed);
}

TEST_F(Aliases, FixedStartOfAnAliasWinsOverAFreeStartOfTheRepresentative) {
  Expr a = variable("a", 3.0, true), b = variable("b", 7.0, false);
  equation(b, a);
  equation(der(b), -b);
  SimplifiedSystem s = eliminate_aliases(flat);
  const FlatVariable& root = variable_named(s, "b");
  EXPECT_DOUBLE_EQ(root.start->value(), 3.0);
  EXPECT_TRUE(root.fixed);
}

TEST_F(Aliases, FixedStartOfTheRepresentativeIsKept) {
  Expr a = variable("a", 3.0, false), b = variable("b", 7.0, true);
  equation(b, a);
  equation(der(b), -b);
  SimplifiedSystem s = eliminate_aliases(flat);
  const FlatVariable& root = variable_named(s, "b");
  EXPECT_DOUBLE_EQ(root.start->value(), 7.0);
  EXPECT_TRUE(root.fixed);
}

TEST_F(Aliases, RedundantAliasEquationIsLeftForDiagnostics) {
  Expr a = variable("a"), b = variable("b"), c = variable("c");
  equation(a, b, "first");
  equation(b, a, "second");  // says nothing new
  equation(c, 2.0 * a);
  SimplifiedSystem s = eliminate_aliases(flat);
  EXPECT_EQ(s.aliases.size(), 1u);
  ASSERT_EQ(s.system.equations.size(), 2u);
  EXPECT_EQ(s.system.equations[0].text, "second");
  EXPECT_EQ(s.system.variables.size(), 2u);  // 2 equations, 2 variables: one too few independent
}

TEST_F(Aliases, RedundantConstantBindingIsNotConsumed) {
  Expr a = variable("a"), b = variable("b");
  equation(a, 1.0, "a = 1");
  equation(b, a, "b = a");
  equation(b, 2.0, "b = 2");  // conflicts: both bound, keep it
  SimplifiedSystem s = eliminate_aliases(flat);
  ASSERT_EQ(s.system.equations.size(), 1u);
  EXPECT_EQ(s.system.equations[0].text, "b = 2");
}

TEST_F(Aliases, VariableEqualToItsNegationIsZero) {
  Expr a = variable("a"), b = variable("b");
  equation(a, b);
  equation(a, -b);
  SimplifiedSystem s = eliminate_aliases(flat);
  EXPECT_TRUE(s.system.variables.empty());
  EXPECT_TRUE(s.system.equations.empty());
  EXPECT_DOUBLE_EQ(alias_value(s, "a"), 0.0);
  EXPECT_DOUBLE_EQ(alias_value(s, "b"), 0.0);
}

TEST_F(Aliases, OtherShapesAreNotAliases) {
  Expr a = variable("a"), b = variable("b"), c = variable("c");
  equation(a, 2.0 * b);
  equation(a, b + c);
  equation(c, b + Expr::time());
  equation(a, der(b));
  equation(a + a, 4.0);
  SimplifiedSystem s = eliminate_aliases(flat);
  EXPECT_TRUE(s.aliases.empty());
  EXPECT_EQ(s.system.equations.size(), 5u);
  EXPECT_EQ(s.system.variables.size(), 3u);
}

TEST_F(Aliases, AliasesAreListedInDeclarationOrderAndInitialEquationsSubstituted) {
  Expr a = variable("a"), b = variable("b"), c = variable("c");
  equation(c, b);
  equation(a, -c);
  equation(der(b), -b);
  flat.initial_equations.push_back({a, 1.0, "", {}, ""});
  SimplifiedSystem s = eliminate_aliases(flat);
  ASSERT_EQ(s.aliases.size(), 2u);
  EXPECT_EQ(s.aliases[0].name, "a");
  EXPECT_EQ(s.aliases[1].name, "c");
  ASSERT_EQ(s.system.initial_equations.size(), 1u);
  EXPECT_TRUE(s.system.initial_equations[0].lhs.same(-b));
}

}  // namespace
}  // namespace causeway::simplify
