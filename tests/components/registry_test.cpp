// Every library type is registered, instantiable, documented and balanced.
#include "core/model/registry.hpp"

#include <gtest/gtest.h>

#include "tests/components/component_harness.hpp"

namespace causeway::components::testing {
namespace {

const char* const kLibraryTypes[] = {
    "ElectricalMagnetic.Analog.Basic.Ground",
    "ElectricalMagnetic.Analog.Basic.Resistor",
    "ElectricalMagnetic.Analog.Basic.Conductor",
    "ElectricalMagnetic.Analog.Basic.Capacitor",
    "ElectricalMagnetic.Analog.Basic.Inductor",
    "ElectricalMagnetic.Analog.Sources.ConstantVoltage",
    "ElectricalMagnetic.Analog.Sources.StepVoltage",
    "ElectricalMagnetic.Analog.Sources.SineVoltage",
    "ElectricalMagnetic.Analog.Sources.ConstantCurrent",
    "ElectricalMagnetic.Analog.Sensors.VoltageSensor",
    "ElectricalMagnetic.Analog.Sensors.CurrentSensor",
    "Blocks.Sources.Constant",
    "Blocks.Sources.Step",
    "Blocks.Sources.Sine",
    "Blocks.Math.Gain",
};

class LibraryType : public ::testing::TestWithParam<const char*> {};

TEST_P(LibraryType, IsRegisteredWithADescription) {
  const model::TypeEntry* entry = model::Registry::global().find(GetParam());
  ASSERT_NE(entry, nullptr);
  EXPECT_FALSE(entry->is_partial);
  EXPECT_FALSE(entry->description.empty());
}

TEST_P(LibraryType, CreatesAnInstanceOfItsType) {
  ComponentHarness h(GetParam());
  EXPECT_EQ(h.component().type_name(), GetParam());
  EXPECT_FALSE(h.component().description().empty());
}

TEST_P(LibraryType, EveryParameterAndVariableIsDescribed) {
  ComponentHarness h(GetParam());
  for (const auto& p : h.component().parameters()) EXPECT_FALSE(p->description.empty()) << p->name;
  for (const auto& v : h.component().variables()) EXPECT_FALSE(v->description.empty()) << v->name;
}

// Modelica's balance rule: equations = unknowns - (flows + inputs of its
// connectors); connection equations supply the rest.
TEST_P(LibraryType, IsBalanced) {
  ComponentHarness h(GetParam());
  EXPECT_EQ(static_cast<int>(h.equations().size()),
            h.unknown_count() - h.connector_flow_and_input_count());
}

// The last part of each name is unique in the library, so `uses:` can name it alone.
TEST_P(LibraryType, IsFoundByItsShortName) {
  std::string full = GetParam();
  std::string last = full.substr(full.rfind('.') + 1);
  EXPECT_EQ(model::Registry::global().lookup_suffix(last), std::vector<std::string>{full});
}

INSTANTIATE_TEST_SUITE_P(Library, LibraryType, ::testing::ValuesIn(kLibraryTypes));

}  // namespace
}  // namespace causeway::components::testing
