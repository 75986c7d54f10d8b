// Tests of core/analysis/initial_conditions.cpp: the conditions that make the
// initial system square, defaulted start values, over-determination.
#include "core/analysis/initial_conditions.hpp"

#include <gtest/gtest.h>

#include "core/analysis/analyze.hpp"
#include "core/common/error.hpp"
#include "tests/core/analysis/netlist_model.hpp"

namespace causeway::analysis {
namespace {

using causeway::testing::simplify_netlist;

std::string rc(const std::string& capacitor_modifier, const std::string& initial) {
  return R"(
model: RC
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources]
components:
  V: {type: ConstantVoltage, V: 10}
  R: {type: Resistor, R: 1000}
  C: {type: Capacitor, C: 1e-6)" +
         capacitor_modifier + R"(}
  G: {type: Ground}
connections:
  - [V.p, R.p]
  - [R.n, C.p]
  - [C.n, V.n, G.p]
)" + initial;
}

TEST(InitialConditions, FixedStartValueIsACondition) {
  DaeForm form = analyze(simplify_netlist(rc(", v: {start: 2.5, fixed: true}", "")));
  ASSERT_EQ(form.initial_conditions.size(), 1u);
  EXPECT_FALSE(form.initial_conditions[0].defaulted);
  EXPECT_NE(form.initial_conditions[0].description.find("= 2.5 (fixed start value)"),
            std::string::npos)
      << form.initial_conditions[0].description;
  EXPECT_TRUE(form.notes.empty());
}

TEST(InitialConditions, DefaultedStateStartsAtItsStartValue) {
  DaeForm form = analyze(simplify_netlist(rc(", v: {start: 4}", "")));
  ASSERT_EQ(form.initial_conditions.size(), 1u);
  const InitialCondition& c = form.initial_conditions[0];
  EXPECT_TRUE(c.defaulted);
  EXPECT_EQ(c.description, "C.v = 4 (start value)");
  ASSERT_EQ(form.notes.size(), 1u);
}

TEST(InitialConditions, SteadyStateConditionOnTheDerivative) {
  DaeForm form = analyze(simplify_netlist(rc("", "initial:\n  - der(C.v) = 0\n")));
  ASSERT_EQ(form.initial_conditions.size(), 1u);
  EXPECT_FALSE(form.initial_conditions[0].defaulted);
  EXPECT_TRUE(form.notes.empty());
}

TEST(InitialConditions, TwoConditionsForOneStateAreOverDetermined) {
  try {
    analyze(simplify_netlist(rc(", v: {start: 0, fixed: true}", "initial:\n  - C.v = 0\n")));
    FAIL() << "expected a ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(e.message().find("the initial system is over-determined"), std::string::npos)
        << e.message();
  }
}

TEST(InitialConditions, ConditionOnAVariableTheStatesDetermineIsOverDetermined) {
  // R.i follows from C.v; giving both is one condition too many.
  try {
    analyze(simplify_netlist(rc("", "initial:\n  - C.v = 0\n  - R.i = 0.01\n")));
    FAIL() << "expected a ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(e.message().find("over-determined"), std::string::npos) << e.message();
    EXPECT_NE(e.message().find("R.i = 0.01"), std::string::npos) << e.message();
  }
}

}  // namespace
}  // namespace causeway::analysis
