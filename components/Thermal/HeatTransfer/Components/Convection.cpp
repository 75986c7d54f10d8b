#include "components/Thermal/HeatTransfer/Components/Convection.hpp"

#include "core/model/registry.hpp"
#include "domains/blocks/RealSignal.hpp"

namespace causeway::components::thermal {

Convection::Convection()
    : solid(connector<domains::thermal::HeatPort_a>("solid")),
      fluid(connector<domains::thermal::HeatPort_b>("fluid")) {
  auto& input = connector<domains::blocks::RealInput>("Gc");
  model::Variable* value = input.find_variable("");
  value->unit = "W/K";
  value->description = "Signal representing the convective thermal conductance in [W/K]";
  Gc = input.value;
  Q_flow = variable("Q_flow", "W", {.description = "Heat flow rate from solid -> fluid"});
  dT = variable("dT", "K", {.description = "Temperature difference solid.T - fluid.T"});
}

void Convection::equations(model::Equations& eq) const {
  eq.add(dT == solid.T - fluid.T);
  eq.add(solid.Q_flow == Q_flow);
  eq.add(fluid.Q_flow == -Q_flow);
  eq.add(Q_flow == Gc * dT);
}

CAUSEWAY_COMPONENT(Convection, "Thermal.HeatTransfer.Components.Convection",
                   "Lumped thermal element for heat convection: Q_flow = Gc*(solid.T - fluid.T)");

}  // namespace causeway::components::thermal
