#pragma once
// ElectricalMagnetic.Analog.Basic.SaturatingInductor: simple model of an
// inductor with saturation (MSL 4.0).
//   connectors  p, n (Pin)
//   parameters  Inom [A] = 1          nominal current
//               Lnom [H] = 1          nominal inductance at nominal current
//               Lzer [H] = 2*Lnom     inductance near current = 0 (> Lnom)
//               Linf [H] = Lnom/2     inductance at large currents (< Lnom)
//               Ipar [A]              computed when the model is built (MSL: a
//                                     parameter with fixed = false), from
//                                     (Lnom - Linf)/(Lzer - Linf) = Ipar/Inom*(pi/2 -
//                                     atan(Ipar/Inom)), so that Lact = Lnom at i = Inom
//   variables   v [V], i [A] (start 0) (OnePort); Lact [H] present inductance;
//               Psi [Wb] present flux
//   equations   OnePort, and
//               Lact = Linf + (Lzer - Linf)*(if noEvent(abs(i)/Ipar < small) then 1
//                                             else atan(i/Ipar)/(i/Ipar))
//               Psi = Linf*i + (Lzer - Linf)*Ipar*atan(i/Ipar)
//               v = der(Psi)
// Ipar is solved by bisection in configure(): x*(pi/2 - atan(x)) rises from 0
// to 1 over x > 0, so the ratio in (0, 1) has one root.
#include "domains/electrical/OnePort.hpp"

namespace causeway::components::electrical {

class SaturatingInductor : public domains::electrical::OnePort {
 public:
  SaturatingInductor();
  void configure(const model::ParameterEvaluator& value) override;
  void equations(model::Equations& eq) const override;

 private:
  model::Expr Inom, Lnom, Lzer, Linf, Ipar, Lact, Psi;
};

}  // namespace causeway::components::electrical
