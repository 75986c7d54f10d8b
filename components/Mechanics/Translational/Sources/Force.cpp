#include "components/Mechanics/Translational/Sources/Force.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::translational {

CAUSEWAY_COMPONENT(Force, "Mechanics.Translational.Sources.Force",
                   "External force acting on a flange, given by the input signal f: flange.f = -f");

}  // namespace causeway::components::translational
