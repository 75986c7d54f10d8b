#include "components/Thermal/HeatTransfer/Sources/PrescribedHeatFlow.hpp"

#include "components/Thermal/HeatTransfer/Sources/heat_flow_law.hpp"
#include "core/model/registry.hpp"
#include "domains/blocks/RealSignal.hpp"

namespace causeway::components::thermal {

PrescribedHeatFlow::PrescribedHeatFlow() : port(connector<domains::thermal::HeatPort_b>("port")) {
  auto& input = connector<domains::blocks::RealInput>("Q_flow");
  model::Variable* value = input.find_variable("");
  value->unit = "W";
  value->description = "Heat flow rate into the network at T_ref, as input signal";
  Q_flow = input.value;
  T_ref = parameter("T_ref", "K", 293.15, "Reference temperature");
  alpha = parameter("alpha", "1/K", 0.0, "Temperature coefficient of heat flow rate");
}

void PrescribedHeatFlow::equations(model::Equations& eq) const {
  eq.add(port.Q_flow == delivered_heat_flow(Q_flow, alpha, port.T, T_ref));
}

CAUSEWAY_COMPONENT(PrescribedHeatFlow, "Thermal.HeatTransfer.Sources.PrescribedHeatFlow",
                   "Prescribed heat flow boundary condition: "
                   "port.Q_flow = -Q_flow*(1 + alpha*(port.T - T_ref)), Q_flow an input");

}  // namespace causeway::components::thermal
