#pragma once
// The piecewise-linear "curve parameter" form shared by MSL 4.0's ideal
// switching elements (IdealDiode, IdealThyristor, the ideal switches): one
// unknown s parametrizes the characteristic, so switching changes no
// structure (Modelica.Electrical.Analog.Ideal, Claus/Otter 1992):
//   v = s*(if off then 1 else Ron) + Vknee
//   i = s*(if off then Goff else 1) + Goff*Vknee
// (s is scaled by MSL's unitCurrent = unitVoltage = 1.)
#include "core/model/equation.hpp"

namespace causeway::components::electrical {

inline void add_ideal_curve(model::Equations& eq, const symbolic::Expr& v,
                            const symbolic::Expr& i, const symbolic::Expr& s,
                            const symbolic::Expr& off, const symbolic::Expr& Ron,
                            const symbolic::Expr& Goff, const symbolic::Expr& Vknee) {
  eq.add(v == s * if_then_else(off, 1.0, Ron) + Vknee);
  eq.add(i == s * if_then_else(off, Goff, 1.0) + Goff * Vknee);
}

inline symbolic::Expr logical_or(const symbolic::Expr& a, const symbolic::Expr& b) {
  return symbolic::Expr::create(symbolic::Op::Or, {a, b});
}
inline symbolic::Expr logical_and(const symbolic::Expr& a, const symbolic::Expr& b) {
  return symbolic::Expr::create(symbolic::Op::And, {a, b});
}
inline symbolic::Expr logical_not(const symbolic::Expr& a) {
  return symbolic::Expr::create(symbolic::Op::Not, {a});
}

}  // namespace causeway::components::electrical
