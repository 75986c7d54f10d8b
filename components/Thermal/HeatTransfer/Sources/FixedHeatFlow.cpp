#include "components/Thermal/HeatTransfer/Sources/FixedHeatFlow.hpp"

#include "components/Thermal/HeatTransfer/Sources/heat_flow_law.hpp"
#include "core/model/registry.hpp"

namespace causeway::components::thermal {

FixedHeatFlow::FixedHeatFlow() : port(connector<domains::thermal::HeatPort_b>("port")) {
  Q_flow = parameter("Q_flow", "W", 1.0, "Fixed heat flow rate at port");
  T_ref = parameter("T_ref", "K", 293.15, "Reference temperature");
  alpha = parameter("alpha", "1/K", 0.0, "Temperature coefficient of heat flow rate");
}

void FixedHeatFlow::equations(model::Equations& eq) const {
  eq.add(port.Q_flow == delivered_heat_flow(Q_flow, alpha, port.T, T_ref));
}

CAUSEWAY_COMPONENT(FixedHeatFlow, "Thermal.HeatTransfer.Sources.FixedHeatFlow",
                   "Fixed heat flow boundary condition: "
                   "port.Q_flow = -Q_flow*(1 + alpha*(port.T - T_ref))");

}  // namespace causeway::components::thermal
