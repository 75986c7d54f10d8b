#include "components/ElectricalMagnetic/Analog/Sources/ConstantCurrent.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

CAUSEWAY_COMPONENT(ConstantCurrent, "ElectricalMagnetic.Analog.Sources.ConstantCurrent",
                   "Source for constant current: i = I, flowing from p through the source to n");

}  // namespace causeway::components::electrical
