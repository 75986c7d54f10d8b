#pragma once
// The temperature-dependent heat flow law shared by FixedHeatFlow and
// PrescribedHeatFlow (MSL 4.0): the source delivers Q_flow at T_ref, scaled
// linearly with the port temperature; the port's flow is into the component,
// so the heat delivered to the network is its negative:
//   port.Q_flow = -Q_flow*(1 + alpha*(port.T - T_ref))
#include "core/symbolic/expr.hpp"

namespace causeway::components::thermal {

inline symbolic::Expr delivered_heat_flow(const symbolic::Expr& Q_flow, const symbolic::Expr& alpha,
                                          const symbolic::Expr& port_T,
                                          const symbolic::Expr& T_ref) {
  return -Q_flow * (1.0 + alpha * (port_T - T_ref));
}

}  // namespace causeway::components::thermal
