// Tests of core/flatten/flatten.cpp: a component tree to the flat DAE with
// hierarchical names, evaluated parameters and every equation.
#include "core/flatten/flatten.hpp"

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "core/common/error.hpp"
#include "core/symbolic/analysis.hpp"
#include "core/symbolic/print.hpp"
#include "tests/core/flatten/test_components.hpp"

namespace causeway::flatten {
namespace {

using namespace causeway::flatten::testing;

// V -- R -- ground: the smallest closed circuit.
struct Circuit {
  Component root;
  Circuit() {
    add<TestSource>(root, "V");
    auto& R = add<TestResistor>(root, "R");
    add<TestGround>(root, "G");
    R.find_parameter("R")->binding =
        2.0 * Expr::symbol(root.add_parameter("R0", "Ohm", 500.0, "").symbol);
    connect(root, {"V.p", "R.p"});
    connect(root, {"R.n", "V.n", "G.p"});
  }
};

TEST(Flatten, NamesFollowTheTree) {
  Circuit c;
  FlatSystem flat = flatten(c.root, "Circuit");
  EXPECT_EQ(flat.model_name, "Circuit");
  std::set<std::string> names;
  for (const auto& v : flat.variables) names.insert(v.name);
  EXPECT_EQ(names,
            (std::set<std::string>{"V.v", "V.i", "V.p.v", "V.p.i", "V.n.v", "V.n.i", "R.v", "R.i",
                                   "R.p.v", "R.p.i", "R.n.v", "R.n.i", "G.p.v", "G.p.i"}));
  std::set<std::string> parameters;
  for (const auto& p : flat.parameters) parameters.insert(p.name);
  EXPECT_EQ(parameters, (std::set<std::string>{"R0", "V.V", "R.R"}));
  for (const auto& v : flat.variables) EXPECT_EQ(symbolic::symbol_name(v.symbol), v.name);
}

TEST(Flatten, SystemIsSquareWithComponentAndConnectionEquations) {
  Circuit c;
  FlatSystem flat = flatten(c.root, "Circuit");
  // OnePort: 3 equations + the law, twice; ground 1; two sets: 1+1 and 2+1.
  EXPECT_EQ(flat.equations.size(), 14u);
  EXPECT_EQ(flat.variables.size(), 14u);
  int from_connections = 0, from_R = 0;
  for (const auto& e : flat.equations) {
    from_connections += e.origin == "connection" ? 1 : 0;
    from_R += e.origin == "R" ? 1 : 0;
  }
  EXPECT_EQ(from_connections, 5);
  EXPECT_EQ(from_R, 4);
  // Every symbol of an equation is a declared variable or parameter.
  std::set<symbolic::SymbolId> declared;
  for (const auto& v : flat.variables) declared.insert(v.symbol);
  for (const auto& p : flat.parameters) declared.insert(p.symbol);
  for (const auto& e : flat.equations)
    for (auto s : symbolic::symbols_of(e.residual()))
      EXPECT_TRUE(declared.count(s)) << e.describe();
}

TEST(Flatten, ParametersAreEvaluatedThroughBindings) {
  Circuit c;
  FlatSystem flat = flatten(c.root, "Circuit");
  std::map<std::string, double> values;
  for (const auto& p : flat.parameters) values[p.name] = p.value;
  EXPECT_DOUBLE_EQ(values.at("R.R"), 1000.0);
  EXPECT_DOUBLE_EQ(values.at("V.V"), 10.0);
  EXPECT_DOUBLE_EQ(values.at("R0"), 500.0);
  // The listing shows the law with hierarchical names.
  EXPECT_NE(flat.to_string().find("R.v = R.R*R.i;"), std::string::npos) << flat.to_string();
}

TEST(Flatten, InitialEquationsAndVariableAttributesAreKept) {
  Circuit c;
  auto& R = child(c.root, "R");
  model::Variable* v = R.find_variable("v");
  v->start = Expr(0.25);
  v->fixed = true;
  c.root.add_initial_equation({v->expr(), Expr(0.25), "", {}, "R.v = 0.25"});
  FlatSystem flat = flatten(c.root, "Circuit");
  ASSERT_EQ(flat.initial_equations.size(), 1u);
  EXPECT_EQ(flat.initial_equations[0].text, "R.v = 0.25");
  for (const auto& fv : flat.variables) {
    if (fv.name != "R.v") continue;
    ASSERT_TRUE(fv.start.has_value());
    EXPECT_TRUE(fv.start->is_constant(0.25));
    EXPECT_TRUE(fv.fixed);
    EXPECT_EQ(fv.component, "R");
  }
}

TEST(Flatten, CyclicParameterBindingIsAModelError) {
  Circuit c;
  auto& R = child(c.root, "R");
  auto& V = child(c.root, "V");
  R.find_parameter("R")->binding = V.find_parameter("V")->expr();
  V.find_parameter("V")->binding = R.find_parameter("R")->expr() + 1.0;
  try {
    flatten(c.root, "Circuit");
    FAIL() << "expected a ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(e.message().find("circular"), std::string::npos) << e.message();
    EXPECT_NE(e.message().find("R.R"), std::string::npos) << e.message();
    EXPECT_NE(e.message().find("V.V"), std::string::npos) << e.message();
  }
}

}  // namespace
}  // namespace causeway::flatten
