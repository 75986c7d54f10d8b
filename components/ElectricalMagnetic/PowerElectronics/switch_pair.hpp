#pragma once
// An ideal transistor (MSL IdealGTOThyristor: conducts forward while fired)
// with an anti-parallel free-wheeling diode (MSL IdealDiode), as MSL 4.0's
// Electrical.PowerConverters build their legs. Both are curve-parameter
// elements, so switching changes no structure:
//   transistor  v  = s_t*(if off_t then 1 else RonTransistor) + VkneeTransistor
//               i_t = s_t*(if off_t then GoffTransistor else 1) + GoffTransistor*VkneeTransistor
//               off_t = s_t < 0 or not fire
//   diode       -v = s_d*(if off_d then 1 else RonDiode) + VkneeDiode
//               i_d = s_d*(if off_d then GoffDiode else 1) + GoffDiode*VkneeDiode
//               off_d = s_d < 0
//   terminal    i = i_t - i_d   (v, i from collector to emitter)
#include "components/ElectricalMagnetic/Analog/Ideal/ideal_curve.hpp"
#include "core/model/component.hpp"

namespace causeway::components::power_electronics {

struct SwitchPairParameters {
  model::Expr RonTransistor, GoffTransistor, VkneeTransistor, RonDiode, GoffDiode, VkneeDiode;
};

struct SwitchPairVariables {
  model::Expr s_t, off_t, i_t, s_d, off_d, i_d;
};

inline void add_switch_pair(model::Equations& eq, const SwitchPairParameters& p,
                            const SwitchPairVariables& x, const model::Expr& v,
                            const model::Expr& i, const model::Expr& fire) {
  using namespace electrical;
  eq.add(x.off_t == logical_or(less(x.s_t, 0.0), logical_not(fire)));
  add_ideal_curve(eq, v, x.i_t, x.s_t, x.off_t, p.RonTransistor, p.GoffTransistor,
                  p.VkneeTransistor);
  eq.add(x.off_d == less(x.s_d, 0.0));
  add_ideal_curve(eq, -v, x.i_d, x.s_d, x.off_d, p.RonDiode, p.GoffDiode, p.VkneeDiode);
  eq.add(i == x.i_t - x.i_d);
}

}  // namespace causeway::components::power_electronics
