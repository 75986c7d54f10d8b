// Tests of core/instantiate/scope.cpp: names written in a netlist resolved in
// a component's scope, with loop variables; errors with suggestions.
#include "core/instantiate/scope.hpp"

#include <gtest/gtest.h>

#include "core/common/error.hpp"
#include "core/netlist/expression_parser.hpp"
#include "tests/core/instantiate/netlist_instance.hpp"

namespace causeway::instantiate {
namespace {

using testing::error_of;
using testing::instance_of;

constexpr const char* kLadder = R"(
model: Ladder
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources]
models:
  Cell:
    uses: [ElectricalMagnetic.Analog.Basic]
    parameters: {R: 1, C: 1 mF}
    components:
      R1: {type: Resistor, R: R}
      C1: {type: Capacitor, C: C}
    connections:
      - [R1.n, C1.p]
    connectors: {p: R1.p, n: R1.n, g: C1.n}
parameters:
  N: 3
  M: 2*N
components:
  V: {type: ConstantVoltage, V: 1}
  G: {type: Ground}
  cell: {type: Cell, count: N}
connections:
  - [V.p, cell[1].p]
  - [V.n, G.p]
  - {for: "i in 1:N-1", connect: [cell[i].n, cell[i+1].p]}
  - {for: "i in 1:N", connect: [cell[i].g, G.p]}
)";

struct LadderScope {
  Instance instance = instance_of(kLadder);
  ParameterTable table;
  LadderScope() {
    for (const auto& p : instance.root->parameters()) table.add(*p);
  }
  Scope scope() { return Scope(*instance.root, table); }
};

netlist::ExprNodePtr parse(const std::string& text) { return netlist::parse_expression(text, {}); }

TEST(Scope, ComponentPathsThroughArraysAndExposedConnectors) {
  LadderScope l;
  EXPECT_EQ(l.scope().component_at(*parse("cell[2].p")).path(), "cell[2].R1.p");
  EXPECT_EQ(l.scope().component_at(*parse("cell[3].C1")).path(), "cell[3].C1");
  Scope looping = l.scope().with_loop_variable("i", 2);
  EXPECT_EQ(looping.component_at(*parse("cell[i+1].n")).path(), "cell[3].R1.n");
}

TEST(Scope, NumericValuesOfParametersThroughBindings) {
  LadderScope l;
  EXPECT_EQ(l.scope().numeric(*parse("N")), 3.0);
  EXPECT_EQ(l.scope().numeric(*parse("M")), 6.0);
  EXPECT_EQ(l.scope().with_loop_variable("k", 5).numeric(*parse("k")), 5.0);
}

TEST(Scope, SymbolicNamesAreTheDeclaredSymbols) {
  LadderScope l;
  model::Component& V = *l.instance.root->find_child("V");
  EXPECT_TRUE(l.scope().symbolic(*parse("V.v")).same(V.find_variable("v")->expr()));
  EXPECT_TRUE(l.scope().symbolic(*parse("N")).same(l.instance.root->find_parameter("N")->expr()));
}

TEST(Scope, UndeclaredNameSuggestsTheClosest) {
  LadderScope l;
  std::string message = error_of([&] { l.scope().symbolic(*parse("V.vv")); });
  EXPECT_NE(message.find("'vv' is not declared in 'V'; did you mean "), std::string::npos)
      << message;
  EXPECT_NE(message.find(" v,"), std::string::npos) << message;
}

TEST(Scope, ArrayWithoutIndexIsExplained) {
  LadderScope l;
  std::string message = error_of([&] { l.scope().component_at(*parse("cell.p")); });
  EXPECT_NE(message.find("'cell' is an array: add an index"), std::string::npos) << message;
}

TEST(Scope, VariableWhereANumberIsNeededIsAnError) {
  LadderScope l;
  std::string message = error_of([&] { l.scope().numeric(*parse("V.v")); });
  EXPECT_NE(message.find("is not a parameter"), std::string::npos) << message;
  std::string connector = error_of([&] { l.scope().component_at(*parse("V.v")); });
  EXPECT_NE(connector.find("not a connector"), std::string::npos) << connector;
}

}  // namespace
}  // namespace causeway::instantiate
