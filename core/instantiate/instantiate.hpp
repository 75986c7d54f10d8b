#pragma once
// Netlist AST → component tree: types resolved, components created (C++
// library types from the registry, netlist sub-models built from their
// declarations), modifiers applied, arrays expanded, connections resolved,
// equations converted to expressions. --set overrides are applied here so
// that counts and ranges see them.
#include <vector>

#include "core/instantiate/instance.hpp"
#include "core/netlist/netlist_ast.hpp"

namespace causeway::instantiate {

// `imported`: the models of imported files (netlist::read_imports).
Instance instantiate(const netlist::ModelDecl& model, const std::vector<netlist::ModelDecl>& imported,
                     const std::vector<ParameterOverride>& overrides = {});

}  // namespace causeway::instantiate
