// Tests of core/analysis/analyze.cpp: the whole structural analysis on
// known models (index 1, 2 and 3, singular, over-determined initialization).
#include "core/analysis/analyze.hpp"

#include <gtest/gtest.h>

#include <set>

#include "core/common/error.hpp"
#include "core/symbolic/analysis.hpp"
#include "tests/core/analysis/netlist_model.hpp"

namespace causeway::analysis {
namespace {

using causeway::testing::simplify_example;
using causeway::testing::simplify_netlist;

std::vector<std::string> state_names(const DaeForm& form) {
  std::vector<std::string> names;
  for (const auto& s : form.slots)
    if (s.differential) names.push_back(s.name);
  return names;
}

// The form's invariants: square, expressions only over slots, derivatives,
// parameters, time and earlier assignments.
void expect_well_formed(const DaeForm& form) {
  EXPECT_EQ(form.residuals.size(), form.slots.size());
  std::set<symbolic::SymbolId> known;
  for (const auto& p : form.parameters) known.insert(p.symbol);
  for (const auto& s : form.slots) {
    known.insert(s.symbol);
    if (s.differential) known.insert(s.derivative);
  }
  for (const auto& a : form.assignments) {
    for (auto s : symbolic::symbols_of(a.value))
      EXPECT_TRUE(known.count(s)) << a.name << " uses " << symbolic::symbol_name(s);
    known.insert(a.symbol);
  }
  for (const auto& r : form.residuals)
    for (auto s : symbolic::symbols_of(r.expr))
      EXPECT_TRUE(known.count(s)) << form.describe(r.origin);
  int differential = static_cast<int>(state_names(form).size());
  EXPECT_EQ(static_cast<int>(form.initial_conditions.size()), differential);
  EXPECT_EQ(form.stats.states, differential);
}

constexpr const char* kRcWithoutInitial = R"(
model: RC
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources]
components:
  V: {type: ConstantVoltage, V: 10}
  R: {type: Resistor, R: 1000}
  C: {type: Capacitor, C: 1e-6}
  G: {type: Ground}
connections:
  - [V.p, R.p]
  - [R.n, C.p]
  - [C.n, V.n, G.p]
)";

TEST(Analyze, RcCircuitHasOneStateAndNeedsNoIndexReduction) {
  DaeForm form = analyze(simplify_example("examples/electrical/rc_step.yaml"));
  expect_well_formed(form);
  EXPECT_EQ(state_names(form), (std::vector<std::string>{"C.v"}));
  EXPECT_EQ(form.stats.differentiated_equations, 0);
  EXPECT_EQ(form.stats.dummy_derivatives, 0);
  EXPECT_EQ(form.stats.structural_index, 1);  // algebraic unknowns remain (Pryce's definition)
  EXPECT_GT(form.stats.aliases, 0);
  EXPECT_EQ(form.model_name, "RCStep");
  // The initial equation C.v = 0 is the one condition; nothing defaulted.
  ASSERT_EQ(form.initial_conditions.size(), 1u);
  EXPECT_FALSE(form.initial_conditions[0].defaulted);
  EXPECT_TRUE(form.notes.empty());
}

TEST(Analyze, SeriesRlcHasTwoStates) {
  DaeForm form = analyze(simplify_example("examples/electrical/series_rlc.yaml"));
  expect_well_formed(form);
  std::vector<std::string> states = state_names(form);
  std::sort(states.begin(), states.end());
  EXPECT_EQ(states, (std::vector<std::string>{"C.v", "L.i"}));
  EXPECT_EQ(form.stats.differentiated_equations, 0);
}

TEST(Analyze, CapacitorAcrossAVoltageSourceIsIndexTwoWithoutStates) {
  DaeForm form = analyze(simplify_netlist(R"(
model: CapacitorOnSource
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources]
components:
  V: {type: SineVoltage, V: 1, f: 50}
  C: {type: Capacitor, C: 1e-6}
  G: {type: Ground}
connections:
  - [V.p, C.p]
  - [V.n, C.n, G.p]
)"));
  expect_well_formed(form);
  // C.v is fixed by the source: its derivative becomes a dummy, no state is left.
  EXPECT_TRUE(state_names(form).empty());
  EXPECT_GE(form.stats.differentiated_equations, 1);
  // Mattsson & Soederlind: one dummy derivative per differentiated equation.
  EXPECT_EQ(form.stats.dummy_derivatives, form.stats.differentiated_equations);
  EXPECT_EQ(form.stats.structural_index, 2);
  EXPECT_TRUE(form.initial_conditions.empty());
}

TEST(Analyze, CartesianPendulumIsIndexThreeWithStatesXAndVx) {
  DaeForm form = analyze(simplify_example("examples/mechanics/pendulum_cartesian.yaml"));
  expect_well_formed(form);
  // The constraint twice, der(x) = vx and der(y) = vy once each.
  EXPECT_EQ(form.stats.differentiated_equations, 4);
  EXPECT_EQ(form.stats.structural_index, 3);
  EXPECT_EQ(form.stats.dummy_derivatives, 4);  // one per differentiated equation
  std::vector<std::string> states = state_names(form);
  std::sort(states.begin(), states.end());
  EXPECT_EQ(states, (std::vector<std::string>{"vx", "x"}));
  // x and vx are fixed: both conditions come from the netlist, none defaulted.
  for (const auto& c : form.initial_conditions) EXPECT_FALSE(c.defaulted) << c.description;
}

TEST(Analyze, MissingGroundIsStructurallySingularNamingTheFreeUnknowns) {
  std::string message;
  try {
    DaeForm form = analyze(simplify_netlist(R"(
model: Floating
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources]
components:
  V: {type: ConstantVoltage, V: 1}
  R: {type: Resistor, R: 10}
connections:
  - [V.p, R.p]
  - [V.n, R.n]
)"));
  } catch (const ModelError& e) {
    message = e.message();
  }
  if (message.empty())
    ADD_FAILURE() << "no ModelError. The redundant Kirchhoff equation V.n.i + R.n.i = 0 "
                    "becomes -R.n.i + R.n.i = 0 after alias substitution; Expr::create does not "
                    "fold -a + a, so the equation keeps R.n.i in its incidence and the system "
                    "looks structurally sound (expr.cpp simplify(), aliases.cpp redundant case)";
  EXPECT_NE(message.find("singular"), std::string::npos) << message;
  EXPECT_NE(message.find("under-determined"), std::string::npos) << message;
  EXPECT_NE(message.find("ground"), std::string::npos) << message;  // the hint
  bool names_a_potential = false;
  for (const char* v : {"V.p.v", "V.n.v", "R.p.v", "R.n.v"})
    names_a_potential = names_a_potential || message.find(v) != std::string::npos;
  EXPECT_TRUE(names_a_potential) << message;
}

TEST(Analyze, MissingGroundWithACapacitorIsStructurallySingular) {
  // The same fault where no equation cancels numerically: a lone capacitor
  // charged by a current source has no reference potential.
  try {
    analyze(simplify_netlist(R"(
model: FloatingCapacitor
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources]
components:
  I: {type: ConstantCurrent, I: 1}
  C: {type: Capacitor, C: 1}
connections:
  - [I.p, C.p]
  - [I.n, C.n]
)"));
    FAIL() << "expected a ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(e.message().find("under-determined"), std::string::npos) << e.message();
  }
}

TEST(Analyze, FixedStartOnADeterminedAlgebraicVariableOverdeterminesInitialization) {
  try {
    analyze(simplify_netlist(R"(
model: RC
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources]
components:
  V: {type: ConstantVoltage, V: 10}
  R: {type: Resistor, R: 1000, v: {start: 1, fixed: true}}
  C: {type: Capacitor, C: 1e-6}
  G: {type: Ground}
connections:
  - [V.p, R.p]
  - [R.n, C.p]
  - [C.n, V.n, G.p]
initial:
  - C.v = 0
)"));
    FAIL() << "expected a ModelError";
  } catch (const ModelError& e) {
    const std::string& m = e.message();
    EXPECT_NE(m.find("over-determined"), std::string::npos) << m;
    EXPECT_TRUE(m.find("fixed start value") != std::string::npos ||
                m.find("C.v = 0") != std::string::npos)
        << m;
  }
}

TEST(Analyze, StateWithoutInitialConditionGetsANote) {
  DaeForm form = analyze(simplify_netlist(kRcWithoutInitial));
  expect_well_formed(form);
  ASSERT_EQ(form.initial_conditions.size(), 1u);
  EXPECT_TRUE(form.initial_conditions[0].defaulted);
  ASSERT_EQ(form.notes.size(), 1u);
  EXPECT_NE(form.notes[0].find("1 state(s) have no initial condition"), std::string::npos)
      << form.notes[0];
  EXPECT_NE(form.notes[0].find("C.v"), std::string::npos) << form.notes[0];
}

TEST(Analyze, StatisticsCountTheFlatSystem) {
  simplify::SimplifiedSystem simplified = simplify_netlist(kRcWithoutInitial);
  DaeForm form = analyze(simplified);
  EXPECT_EQ(form.stats.flat_equations, static_cast<int>(simplified.system.equations.size()));
  EXPECT_EQ(form.stats.flat_unknowns, static_cast<int>(simplified.system.variables.size()));
  EXPECT_EQ(form.stats.aliases, static_cast<int>(simplified.aliases.size()));
  EXPECT_EQ(form.aliases.size(), simplified.aliases.size());
  // Every variable of the simplified system is a slot or an assignment.
  EXPECT_EQ(form.slots.size() + form.assignments.size(), simplified.system.variables.size() + 0u)
      << "slots " << form.slots.size() << ", assignments " << form.assignments.size();
}

}  // namespace
}  // namespace causeway::analysis
