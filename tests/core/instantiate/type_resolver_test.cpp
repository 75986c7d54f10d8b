// Tests of core/instantiate/type_resolver.cpp: `type:` names through models,
// full names and `uses`; ambiguous and unknown names.
#include "core/instantiate/type_resolver.hpp"

#include <gtest/gtest.h>

#include "core/common/error.hpp"
#include "core/model/registry.hpp"
#include "core/netlist/netlist_reader.hpp"
#include "tests/core/instantiate/netlist_instance.hpp"

namespace causeway::instantiate {
namespace {

using testing::error_of;

// Two packages with a type of the same short name, for ambiguity.
class TestThing : public model::Component {};
CAUSEWAY_COMPONENT(TestThing, "TestPackA.Thing", "A test type");
CAUSEWAY_COMPONENT(TestThing, "TestPackB.Thing", "Another test type");

netlist::ModelDecl model_with(const std::string& uses, const std::string& models = "") {
  return netlist::read_netlist_string(
      "model: M\nuses: " + uses + "\n" + models +
          "components:\n  G: {type: ElectricalMagnetic.Analog.Basic.Ground}\n",
      "test.yaml");
}

TEST(TypeResolver, FullDottedNameNeedsNoUses) {
  netlist::ModelDecl m = model_with("[]");
  ResolvedType t =
      resolve_type("ElectricalMagnetic.Analog.Basic.Resistor", {}, {&m, nullptr, nullptr});
  EXPECT_EQ(t.registry_name, "ElectricalMagnetic.Analog.Basic.Resistor");
  EXPECT_EQ(t.netlist_model, nullptr);
}

TEST(TypeResolver, ShortNameUnderAPackageOfUses) {
  netlist::ModelDecl m = model_with("[ElectricalMagnetic.Analog.Basic, Blocks.Sources]");
  EXPECT_EQ(resolve_type("Capacitor", {}, {&m, nullptr, nullptr}).registry_name,
            "ElectricalMagnetic.Analog.Basic.Capacitor");
  EXPECT_EQ(resolve_type("Step", {}, {&m, nullptr, nullptr}).registry_name, "Blocks.Sources.Step");
}

TEST(TypeResolver, UsesOfAnEnclosingModelApply) {
  netlist::ModelDecl outer = model_with("[ElectricalMagnetic.Analog.Basic]");
  netlist::ModelDecl inner = model_with("[]");
  TypeScope outer_scope{&outer, nullptr, nullptr};
  EXPECT_EQ(resolve_type("Inductor", {}, {&inner, &outer_scope, nullptr}).registry_name,
            "ElectricalMagnetic.Analog.Basic.Inductor");
}

TEST(TypeResolver, NetlistModelsComeFirst) {
  netlist::ModelDecl m =
      model_with("[ElectricalMagnetic.Analog.Basic]",
                 "models:\n  Resistor:\n    components:\n      G: {type: Ground}\n");
  ResolvedType t = resolve_type("Resistor", {}, {&m, nullptr, nullptr});
  ASSERT_NE(t.netlist_model, nullptr);
  EXPECT_EQ(t.netlist_model->name.value, "Resistor");
  EXPECT_TRUE(t.registry_name.empty());
}

TEST(TypeResolver, AmbiguousShortNameListsTheCandidates) {
  netlist::ModelDecl m = model_with("[TestPackA, TestPackB]");
  std::string message = error_of([&] { resolve_type("Thing", {}, {&m, nullptr, nullptr}); });
  EXPECT_NE(message.find("type 'Thing' is ambiguous"), std::string::npos) << message;
  EXPECT_NE(message.find("TestPackA.Thing, TestPackB.Thing"), std::string::npos) << message;
}

TEST(TypeResolver, NameOutsideUsesSaysWhereItExists) {
  netlist::ModelDecl m = model_with("[Blocks.Sources]");
  std::string message = error_of([&] { resolve_type("Resistor", {}, {&m, nullptr, nullptr}); });
  EXPECT_NE(message.find(
                "unknown type 'Resistor'; it exists as ElectricalMagnetic.Analog.Basic.Resistor"),
            std::string::npos)
      << message;
}

TEST(TypeResolver, MisspelledNameSuggestsTheClosest) {
  netlist::ModelDecl m = model_with("[ElectricalMagnetic.Analog.Basic]");
  SourceLocation where{"test.yaml", 7, 9};
  try {
    resolve_type("Resistr", where, {&m, nullptr, nullptr});
    FAIL() << "expected a ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(e.message().find("unknown type 'Resistr'; did you mean Resistor"), std::string::npos)
        << e.message();
    EXPECT_EQ(e.where().line, 7);
  }
}

TEST(TypeResolver, InstantiatingAnAmbiguousTypeFails) {
  std::string message = error_of([] {
    testing::instance_of(
        "model: M\nuses: [TestPackA, TestPackB]\ncomponents:\n  t: {type: Thing}\n");
  });
  EXPECT_NE(message.find("ambiguous"), std::string::npos) << message;
}

}  // namespace
}  // namespace causeway::instantiate
