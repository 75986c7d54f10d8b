#pragma once
// Parameter bindings evaluated in dependency order (R: R0, tau: R*C, ...).
#include <vector>

#include "core/flatten/flat_system.hpp"

namespace causeway::flatten {

// Sets each parameter's value; ModelError naming the cycle when bindings are
// circular, or naming the parameter when its binding uses an unknown.
void evaluate_parameters(std::vector<FlatParameter>& parameters);

}  // namespace causeway::flatten
