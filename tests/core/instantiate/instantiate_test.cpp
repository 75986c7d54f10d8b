// Tests of core/instantiate/instantiate.cpp: modifiers with units, variable
// modifiers, arrays and for connections, sub-model connectors, extends and
// --set overrides.
#include "core/instantiate/instantiate.hpp"

#include <gtest/gtest.h>

#include <set>

#include "core/common/error.hpp"
#include "tests/core/instantiate/netlist_instance.hpp"

namespace causeway::instantiate {
namespace {

using testing::error_of;
using testing::instance_of;
using testing::parameter_values;

std::string circuit(const std::string& resistor_modifiers, const std::string& extra = "") {
  return R"(
model: Circuit
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources]
parameters:
  R0: {value: 1 kOhm}
components:
  V: {type: ConstantVoltage, V: 10}
  R: {type: Resistor)" +
         resistor_modifiers + R"(}
  C: {type: Capacitor, C: 1 uF}
  G: {type: Ground}
connections:
  - [V.p, R.p]
  - [R.n, C.p]
  - [C.n, V.n, G.p]
)" + extra;
}

std::vector<std::vector<std::string>> connection_paths(const model::Component& c) {
  std::vector<std::vector<std::string>> result;
  for (const auto& connection : c.connections()) {
    std::vector<std::string> paths;
    for (const auto* connector : connection.connectors) paths.push_back(connector->path());
    result.push_back(paths);
  }
  return result;
}

TEST(Instantiate, QuantityModifiersAreConvertedToSi) {
  Instance instance = instance_of(circuit(", R: 2 kOhm"));
  auto values = parameter_values(instance);
  EXPECT_DOUBLE_EQ(values.at("R.R"), 2000.0);
  EXPECT_DOUBLE_EQ(values.at("C.C"), 1e-6);
  EXPECT_DOUBLE_EQ(values.at("R0"), 1000.0);
  EXPECT_DOUBLE_EQ(values.at("R.T_ref"), 300.15);  // untouched default
}

TEST(Instantiate, ExpressionModifiersUseParametersInScope) {
  Instance instance = instance_of(circuit(", R: 2*R0 + 5"));
  EXPECT_DOUBLE_EQ(parameter_values(instance).at("R.R"), 2005.0);
}

TEST(Instantiate, WrongDimensionNamesBothUnits) {
  std::string message = error_of([] { instance_of(circuit(", R: 2 kV")); });
  EXPECT_NE(message.find("'kV'"), std::string::npos) << message;
  EXPECT_NE(message.find("'Ohm'"), std::string::npos) << message;
}

TEST(Instantiate, VariableModifiersSetStartAndFixed) {
  Instance instance = instance_of(circuit(", v: {start: 2 V, fixed: true, stateSelect: prefer}"));
  model::Variable* v = instance.root->find_child("R")->find_variable("v");
  ASSERT_TRUE(v->start.has_value());
  EXPECT_TRUE(v->start->is_constant(2.0));
  EXPECT_TRUE(v->fixed);
  EXPECT_EQ(v->state_select, model::StateSelect::Prefer);
  model::Variable* i = instance.root->find_child("R")->find_variable("i");
  EXPECT_FALSE(i->fixed);
}

TEST(Instantiate, UnknownModifierListsTheValidNames) {
  std::string message = error_of([] { instance_of(circuit(", Rr: 5")); });
  EXPECT_NE(message.find("no parameter or variable 'Rr'"), std::string::npos) << message;
  EXPECT_NE(message.find("did you mean R"), std::string::npos) << message;
  EXPECT_NE(message.find("Resistor has R, T_ref, alpha"), std::string::npos) << message;
}

TEST(Instantiate, UnknownVariableAttributeIsAnError) {
  std::string message = error_of([] { instance_of(circuit(", v: {strat: 1}")); });
  EXPECT_NE(message.find("unknown attribute 'strat'"), std::string::npos) << message;
}

TEST(Instantiate, ExperimentAndOutputsAreRead) {
  Instance instance = instance_of(
      circuit("", "experiment: {stopTime: 10 ms, interval: 10 us}\noutputs: [C.v, R.*]\n"));
  EXPECT_DOUBLE_EQ(*instance.experiment.stop_time, 0.01);
  EXPECT_DOUBLE_EQ(*instance.experiment.interval, 1e-5);
  EXPECT_FALSE(instance.experiment.start_time.has_value());
  ASSERT_EQ(instance.outputs.size(), 2u);
  EXPECT_EQ(instance.outputs[1].pattern, "R.*");
  EXPECT_EQ(instance.component_count, 4);
  EXPECT_EQ(instance.model_name, "Circuit");
}

constexpr const char* kLadder = R"(
model: Ladder
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources]
models:
  Cell:
    uses: [ElectricalMagnetic.Analog.Basic]
    parameters: {R: 1, C: 1 mF}
    components:
      R1: {type: Resistor, R: R}
      C1: {type: Capacitor, C: C, v: {start: 0, fixed: true}}
    connections:
      - [R1.n, C1.p]
    connectors: {p: R1.p, n: R1.n, g: C1.n}
parameters:
  N: 3
components:
  V: {type: ConstantVoltage, V: 1}
  G: {type: Ground}
  cell: {type: Cell, count: N, R: 2}
connections:
  - [V.p, cell[1].p]
  - [V.n, G.p]
  - {for: "i in 1:N-1", connect: [cell[i].n, cell[i+1].p]}
  - {for: "i in 1:N", connect: [cell[i].g, G.p]}
)";

TEST(Instantiate, CountMakesAnArrayAndForConnectsItsNeighbours) {
  Instance instance = instance_of(kLadder);
  for (const char* name : {"cell[1]", "cell[2]", "cell[3]"})
    EXPECT_NE(instance.root->find_child(name), nullptr) << name;
  EXPECT_EQ(instance.root->find_child("cell[4]"), nullptr);
  using Paths = std::vector<std::vector<std::string>>;
  EXPECT_EQ(connection_paths(*instance.root), (Paths{{"V.p", "cell[1].R1.p"},
                                                     {"V.n", "G.p"},
                                                     {"cell[1].R1.n", "cell[2].R1.p"},
                                                     {"cell[2].R1.n", "cell[3].R1.p"},
                                                     {"cell[1].C1.n", "G.p"},
                                                     {"cell[2].C1.n", "G.p"},
                                                     {"cell[3].C1.n", "G.p"}}));
  // Inside each cell its own connect statement.
  EXPECT_EQ(connection_paths(*instance.root->find_child("cell[2]")),
            (Paths{{"cell[2].R1.n", "cell[2].C1.p"}}));
  // The modifier R: 2 on the array reaches every cell's resistor.
  auto values = parameter_values(instance);
  for (const char* name : {"cell[1].R1.R", "cell[3].R1.R"})
    EXPECT_DOUBLE_EQ(values.at(name), 2.0) << name;
  EXPECT_DOUBLE_EQ(values.at("cell[2].C1.C"), 1e-3);
}

TEST(Instantiate, ExposedConnectorIsTheInnerOne) {
  Instance instance = instance_of(kLadder);
  model::Component* cell = instance.root->find_child("cell[2]");
  EXPECT_EQ(cell->find_child("p"), cell->find_child("R1")->find_child("p"));
  EXPECT_EQ(cell->find_child("g"), cell->find_child("C1")->find_child("n"));
}

TEST(Instantiate, SetOverridesTopLevelCountBeforeArraysAreMade) {
  Instance instance = instance_of(kLadder, {{"N", "5"}});
  EXPECT_NE(instance.root->find_child("cell[5]"), nullptr);
  EXPECT_EQ(instance.root->find_child("cell[6]"), nullptr);
  EXPECT_EQ(connection_paths(*instance.root).size(), 2u + 4u + 5u);
}

TEST(Instantiate, SetOverridesAComponentParameterWithAUnit) {
  Instance instance = instance_of(circuit(", R: R0"), {{"R.R", "2 kOhm"}, {"C.C", "4.7 uF"}});
  auto values = parameter_values(instance);
  EXPECT_DOUBLE_EQ(values.at("R.R"), 2000.0);
  EXPECT_DOUBLE_EQ(values.at("C.C"), 4.7e-6);
}

TEST(Instantiate, SetWithAPlainNumberIsInSiUnits) {
  // NETLIST.md 1.1 and 3: a number is in SI units; --set takes numbers or quantities.
  std::string message = error_of([] { instance_of(circuit(""), {{"C.C", "4.7e-6"}}); });
  if (!message.empty()) ADD_FAILURE() << "--set C.C=4.7e-6 is rejected: " << message;
  Instance instance = instance_of(circuit(""), {{"C.C", "4.7e-6"}});
  EXPECT_DOUBLE_EQ(parameter_values(instance).at("C.C"), 4.7e-6);
}

TEST(Instantiate, SetTakesTheUnitATopLevelValueIsWrittenIn) {
  // NETLIST.md 1: `R0: {value: 1 kOhm}` has no `unit:` and takes Ohm from its
  // value; `--set R0=2 kOhm` must then be accepted (the netlist of NETLIST.md 1).
  std::string message = error_of([] { instance_of(circuit(", R: R0"), {{"R0", "2 kOhm"}}); });
  if (!message.empty())
    ADD_FAILURE() << "--set R0=2 kOhm rejected for a parameter whose unit comes from its value: "
                  << message;
  Instance instance = instance_of(circuit(", R: R0"), {{"R0", "2 kOhm"}});
  EXPECT_DOUBLE_EQ(parameter_values(instance).at("R.R"), 2000.0);
}

TEST(Instantiate, SetOfAnUnknownNameSuggestsTheClosest) {
  std::string top = error_of([] { instance_of(kLadder, {{"NN", "4"}}); });
  EXPECT_NE(top.find("--set NN: no parameter 'NN' at the top level; did you mean N?"),
            std::string::npos)
      << top;
  std::string nested = error_of([] { instance_of(circuit(""), {{"R.RR", "4"}}); });
  EXPECT_NE(nested.find("no parameter 'RR' in 'R'; did you mean R"), std::string::npos) << nested;
  std::string unit = error_of([] { instance_of(circuit(""), {{"R.R", "3 kg"}}); });
  EXPECT_NE(unit.find("--set R.R=3 kg"), std::string::npos) << unit;
}

constexpr const char* kExtends = R"(
model: WithCubic
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources]
models:
  CubicResistor:
    extends: ElectricalMagnetic.Analog.Interfaces.OnePort
    parameters:
      R0: {value: 1, unit: Ohm}
      k: {value: 1, unit: V/A3}
    equations:
      - v = R0*i + k*i^3
components:
  V: {type: ConstantVoltage, V: 2}
  Rnl: {type: CubicResistor, k: 0.5}
  G: {type: Ground}
connections:
  - [V.p, Rnl.p]
  - [V.n, Rnl.n, G.p]
)";

TEST(Instantiate, ExtendsGivesTheBaseDeclarationsAndTheExtraEquation) {
  Instance instance = instance_of(kExtends);
  model::Component* r = instance.root->find_child("Rnl");
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->type_name(), "CubicResistor");
  EXPECT_NE(r->find_child("p"), nullptr);
  EXPECT_NE(r->find_child("n"), nullptr);
  EXPECT_NE(r->find_variable("v"), nullptr);
  EXPECT_NE(r->find_variable("i"), nullptr);
  model::Equations eq;
  r->collect_equations(eq);
  EXPECT_EQ(eq.list().size(), 4u);  // OnePort's three and the law
  EXPECT_EQ(eq.list().back().text, "v = R0*i + k*i^3");
  auto values = parameter_values(instance);
  EXPECT_DOUBLE_EQ(values.at("Rnl.k"), 0.5);
  EXPECT_DOUBLE_EQ(values.at("Rnl.R0"), 1.0);
}

// `extends: {type: Base, R1.R: ...}` modifies an inner component of the base.
TEST(Instantiate, ExtendsModifiesInnerComponentsOfTheBase) {
  Instance instance = instance_of(R"(
model: Derived
uses: [ElectricalMagnetic.Analog.Basic]
models:
  Divider:
    components:
      R1: {type: Resistor, R: 1}
      R2: {type: Resistor, R: 2}
    connections:
      - [R1.n, R2.p]
    connectors: {p: R1.p, n: R2.n}
  Stiffer:
    extends: {type: Divider, R1.R: 10, R2.R: 20}
components:
  d: {type: Stiffer}
  G: {type: Ground}
connections:
  - [d.n, G.p]
  - [d.p, G.p]
)");
  auto values = parameter_values(instance);
  EXPECT_DOUBLE_EQ(values.at("d.R1.R"), 10.0);
  EXPECT_DOUBLE_EQ(values.at("d.R2.R"), 20.0);
}

TEST(Instantiate, PartialTypeCannotBeInstantiated) {
  std::string message = error_of([] {
    instance_of(
        "model: M\ncomponents:\n  P: {type: ElectricalMagnetic.Analog.Interfaces.OnePort}\n");
  });
  EXPECT_NE(message.find("is a partial model"), std::string::npos) << message;
}

TEST(Instantiate, ParameterWithoutValueNeedsOne) {
  std::string message = error_of([] {
    instance_of(
        "model: M\nparameters:\n  p: {unit: V}\nvariables: {x: {}}\nequations:\n  - x = p\n");
  });
  EXPECT_NE(message.find("parameter 'p' has no value"), std::string::npos) << message;
  Instance given = instance_of(
      "model: M\nparameters:\n  p: {unit: V}\nvariables: {x: {}}\nequations:\n  - x = p\n",
      {{"p", "3 kV"}});
  EXPECT_DOUBLE_EQ(parameter_values(given).at("p"), 3000.0);
}

}  // namespace
}  // namespace causeway::instantiate
