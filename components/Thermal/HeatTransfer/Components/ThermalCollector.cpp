#include "components/Thermal/HeatTransfer/Components/ThermalCollector.hpp"

#include <string>

#include "core/common/error.hpp"
#include "core/model/registry.hpp"

namespace causeway::components::thermal {

ThermalCollector::ThermalCollector() : port_b(connector<domains::thermal::HeatPort_b>("port_b")) {
  m = integer_parameter("m", 3, "Number of collected heat flows");
}

void ThermalCollector::configure(const model::ParameterEvaluator& value) {
  const double count = value(m);
  if (!(count >= 1) || count != static_cast<double>(static_cast<long>(count)))
    throw ModelError("m = " + std::to_string(count) + " must be an integer >= 1", where(), path());
  for (long i = 1; i <= static_cast<long>(count); ++i)
    port_a_.push_back(
        &connector<domains::thermal::HeatPort_a>("port_a[" + std::to_string(i) + "]"));
}

void ThermalCollector::equations(model::Equations& eq) const {
  model::Expr total = port_b.Q_flow;
  for (const auto* port : port_a_) total = total + port->Q_flow;
  eq.add(total == 0.0);
  for (const auto* port : port_a_) eq.add(port->T == port_b.T);
}

CAUSEWAY_COMPONENT(
    ThermalCollector, "Thermal.HeatTransfer.Components.ThermalCollector",
    "Collects m heat flows: port_a[i].T = port_b.T, port_b.Q_flow + sum(port_a.Q_flow) = 0");

}  // namespace causeway::components::thermal
