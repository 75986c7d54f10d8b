// Every library type is registered, instantiable, documented and balanced.
#include "core/model/registry.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "tests/components/component_harness.hpp"

namespace causeway::components::testing {
namespace {

// Every registered type that is neither partial nor a connector: a new
// component is checked here without being listed anywhere.
std::vector<std::string> library_types() {
  std::vector<std::string> types;
  const auto& registry = model::Registry::global();
  for (const std::string& name : registry.names()) {
    const model::TypeEntry* entry = registry.find(name);
    if (entry->is_partial || name.rfind("Test", 0) == 0) continue;
    if (registry.create(name)->is_connector()) continue;
    types.push_back(name);
  }
  return types;
}

class LibraryType : public ::testing::TestWithParam<std::string> {};

// Table blocks have an empty table by default (as in MSL), which is an
// error when built: give every such type a small table.
void give_tables(model::Component& c) {
  model::ArrayParameter* table = c.find_array("table");
  if (!table || !table->matrix || table->rows > 0) return;
  std::vector<symbolic::Expr> rows{0.0, 0.0, 1.0, 0.0, 1.0, 2.0, 1.0, 3.0, 4.0};
  table->assign_matrix(3, 3, rows);
}

TEST_P(LibraryType, IsRegisteredWithADescription) {
  const model::TypeEntry* entry = model::Registry::global().find(GetParam());
  ASSERT_NE(entry, nullptr);
  EXPECT_FALSE(entry->is_partial);
  EXPECT_FALSE(entry->description.empty());
}

TEST_P(LibraryType, CreatesAnInstanceOfItsType) {
  ComponentHarness h(GetParam(), give_tables);
  EXPECT_EQ(h.component().type_name(), GetParam());
  EXPECT_FALSE(h.component().description().empty());
}

TEST_P(LibraryType, EveryParameterAndVariableIsDescribed) {
  ComponentHarness h(GetParam(), give_tables);
  for (const auto& p : h.component().parameters()) EXPECT_FALSE(p->description.empty()) << p->name;
  for (const auto& v : h.component().variables()) EXPECT_FALSE(v->description.empty()) << v->name;
}

// Modelica's balance rule: equations = unknowns - (flows + inputs of its
// connectors); connection equations supply the rest.
TEST_P(LibraryType, IsBalanced) {
  ComponentHarness h(GetParam(), give_tables);
  EXPECT_EQ(static_cast<int>(h.equations().size()) + h.when_equation_count(),
            h.unknown_count() - h.connector_flow_and_input_count());
}

// `uses:` with the type's package finds it by its last part.
TEST_P(LibraryType, IsFoundByItsShortName) {
  std::string full = GetParam();
  std::string last = full.substr(full.rfind('.') + 1);
  auto found = model::Registry::global().lookup_suffix(last);
  EXPECT_NE(std::find(found.begin(), found.end(), full), found.end());
}

INSTANTIATE_TEST_SUITE_P(Library, LibraryType, ::testing::ValuesIn(library_types()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string name = info.param;
                           for (char& c : name) if (c == '.') c = '_';
                           return name;
                         });

}  // namespace
}  // namespace causeway::components::testing
