#pragma once
// Test helper: an inline netlist instantiated, and its flat parameters by name.
#include <map>
#include <string>

#include "core/flatten/flatten.hpp"
#include "core/instantiate/instantiate.hpp"
#include "core/netlist/netlist_reader.hpp"

namespace causeway::instantiate::testing {

inline Instance instance_of(const std::string& text,
                            const std::vector<ParameterOverride>& overrides = {}) {
  return instantiate(netlist::read_netlist_string(text, "test.yaml"), {}, overrides);
}

// Flattens the instance and returns every parameter's value by name.
inline std::map<std::string, double> parameter_values(Instance& instance) {
  flatten::FlatSystem flat = flatten::flatten(*instance.root, instance.model_name);
  std::map<std::string, double> values;
  for (const auto& p : flat.parameters) values[p.name] = p.value;
  return values;
}

// The message of the ModelError `f` throws, or "" when it does not throw.
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const ModelError& e) {
    return e.message();
  }
  return "";
}

}  // namespace causeway::instantiate::testing
