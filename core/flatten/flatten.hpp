#pragma once
// Component tree → flat DAE: collects parameters (and evaluates them),
// variables, each component's equations, and the equations of connection sets
// (potentials equal, flows sum to zero, unconnected flows zero, each input
// driven by exactly one output).
#include "core/flatten/flat_system.hpp"
#include "core/model/component.hpp"

namespace causeway::flatten {

// Names every symbol after its place in the tree, then flattens. Throws
// ModelError for incompatible connectors, undriven or doubly driven inputs
// and cyclic parameter bindings.
FlatSystem flatten(model::Component& root, const std::string& model_name);

}  // namespace causeway::flatten
