#include "components/Thermal/HeatTransfer/Sources/PrescribedTemperature.hpp"

#include "core/model/registry.hpp"
#include "domains/blocks/RealSignal.hpp"

namespace causeway::components::thermal {

PrescribedTemperature::PrescribedTemperature()
    : port(connector<domains::thermal::HeatPort_b>("port")) {
  auto& input = connector<domains::blocks::RealInput>("T");
  model::Variable* value = input.find_variable("");
  value->unit = "K";
  value->description = "Temperature at port as input signal";
  T = input.value;
}

CAUSEWAY_COMPONENT(PrescribedTemperature, "Thermal.HeatTransfer.Sources.PrescribedTemperature",
                   "Variable temperature boundary condition in Kelvin: port.T = T (input)");

}  // namespace causeway::components::thermal
