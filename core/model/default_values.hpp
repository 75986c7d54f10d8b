#pragma once
// A component on its own, outside any model (`causeway info`, component
// tests): its configure() run with every parameter at its declared default.
#include "core/model/component.hpp"

namespace causeway::model {

// ModelError when a default names something that is not one of the
// component's own parameters, or when defaults refer to each other in a cycle.
void configure_with_defaults(Component& component);

}  // namespace causeway::model
