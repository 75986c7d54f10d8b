#pragma once
// Test helper: a netlist (inline text or an example file) through
// instantiate → flatten → simplify, the input of the analysis stage.
// Shared by the analysis and compile tests; needs CAUSEWAY_SOURCE_DIR.
#include <string>

#include "core/flatten/flatten.hpp"
#include "core/instantiate/instantiate.hpp"
#include "core/netlist/netlist_reader.hpp"
#include "core/simplify/aliases.hpp"

namespace causeway::testing {

inline std::string example_path(const std::string& relative) {
  return std::string(CAUSEWAY_SOURCE_DIR) + "/" + relative;
}

inline simplify::SimplifiedSystem simplify_model(const netlist::ModelDecl& decl) {
  instantiate::Instance instance = instantiate::instantiate(decl, {});
  flatten::FlatSystem flat = flatten::flatten(*instance.root, instance.model_name);
  return simplify::eliminate_aliases(std::move(flat));
}

inline simplify::SimplifiedSystem simplify_netlist(const std::string& text) {
  return simplify_model(netlist::read_netlist_string(text, "test.yaml"));
}

inline simplify::SimplifiedSystem simplify_example(const std::string& relative) {
  return simplify_model(netlist::read_netlist_file(example_path(relative)));
}

}  // namespace causeway::testing
