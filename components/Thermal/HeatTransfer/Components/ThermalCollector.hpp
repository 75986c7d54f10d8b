#pragma once
// Thermal.HeatTransfer.Components.ThermalCollector: collects m heat flows
// into one port (MSL 4.0).
//   connectors  port_a[1..m] (HeatPort_a), port_b (HeatPort_b)
//   parameters  m = 3   number of collected heat flows (Integer, m >= 1)
//   equations   port_b.Q_flow + sum(port_a[i].Q_flow) = 0
//               port_a[i].T = port_b.T,  i = 1..m
// The ports port_a[i] are declared once m is known (configure()).
#include <vector>

#include "core/model/component.hpp"
#include "domains/thermal/HeatPort.hpp"

namespace causeway::components::thermal {

class ThermalCollector : public model::Component {
 public:
  ThermalCollector();
  void configure(const model::ParameterEvaluator& value) override;
  void equations(model::Equations& eq) const override;

 private:
  model::Expr m;
  domains::thermal::HeatPort_b& port_b;
  std::vector<const domains::thermal::HeatPort_a*> port_a_;
};

}  // namespace causeway::components::thermal
