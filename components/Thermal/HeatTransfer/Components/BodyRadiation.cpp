#include "components/Thermal/HeatTransfer/Components/BodyRadiation.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::thermal {

CAUSEWAY_COMPONENT(BodyRadiation, "Thermal.HeatTransfer.Components.BodyRadiation",
                   "Lumped thermal element for radiation heat transfer: "
                   "Q_flow = Gr*sigma*(port_a.T^4 - port_b.T^4)");

}  // namespace causeway::components::thermal
