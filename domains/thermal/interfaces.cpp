// Registers the heat-transfer connectors and partial models under
// Thermal.HeatTransfer.Interfaces.
#include "core/model/registry.hpp"
#include "domains/thermal/Element1D.hpp"
#include "domains/thermal/HeatPort.hpp"

namespace causeway::domains::thermal {

CAUSEWAY_COMPONENT(HeatPort, "Thermal.HeatTransfer.Interfaces.HeatPort",
                   "Thermal port for 1-dim. heat transfer: temperature T [K], heat flow rate "
                   "Q_flow [W] into the component");
CAUSEWAY_COMPONENT(HeatPort_a, "Thermal.HeatTransfer.Interfaces.HeatPort_a",
                   "Thermal port for 1-dim. heat transfer (filled icon; a HeatPort)");
CAUSEWAY_COMPONENT(HeatPort_b, "Thermal.HeatTransfer.Interfaces.HeatPort_b",
                   "Thermal port for 1-dim. heat transfer (hollow icon; a HeatPort)");
CAUSEWAY_PARTIAL(Element1D, "Thermal.HeatTransfer.Interfaces.Element1D",
                 "Partial heat transfer element with two heat ports that does not store energy: "
                 "dT = port_a.T - port_b.T, port_a.Q_flow = Q_flow, port_b.Q_flow = -Q_flow");

}  // namespace causeway::domains::thermal
