#pragma once
// ElectricalMagnetic.Analog.Semiconductors.ZDiode: Zener diode with 3 working
// areas (MSL 4.0).
//   connectors  p, n (Pin); heatPort (HeatPort_a) if useHeatPort
//   parameters  Ids    [A]   = 1e-6   saturation current
//               Vt     [V]   = 0.04   voltage equivalent of temperature (kT/qn)
//               Maxexp       = 30     max. exponent for linear continuation
//               R      [Ohm] = 1e8    parallel ohmic resistance
//               Bv     [V]   = 5.1    breakthrough voltage = Zener- or Z-voltage
//               Ibv    [A]   = 0.7    breakthrough knee current
//               Nbv          = 0.74   breakthrough emission coefficient
//   variables   v [V], i [A] (OnePort)
//   equations   OnePort, and
//               i = if v > Maxexp*Vt then Ids*(exp(Maxexp)*(1 + v/Vt - Maxexp) - 1) + v/R
//                   else if v + Bv < -Maxexp*Nbv*Vt
//                     then -Ids - Ibv*exp(Maxexp)*(1 - (v + Bv)/(Nbv*Vt) - Maxexp) + v/R
//                   else Ids*(exp(v/Vt) - 1) - Ibv*exp(-(v + Bv)/(Nbv*Vt)) + v/R
//   MSL writes this as smooth(1, ...): the branches join with their first
//   derivatives, so the relations are noEvent here, as Diode's exlin.
//   In breakdown (reverse current I >> Ids, far from the linear region)
//   v = -Bv - Nbv*Vt*ln(I/Ibv): about -Bv at the knee current Ibv.
//   heat port   MSL's ConditionalHeatPort: useHeatPort = false, T [K] = 293.15;
//               LossPower [W] = v*i leaves via heatPort; T_heatPort [K]
//               (no temperature dependence of the electrical behaviour, as in MSL)
#include <optional>

#include "components/ElectricalMagnetic/Analog/Interfaces/ConditionalHeatPort.hpp"
#include "domains/electrical/OnePort.hpp"

namespace causeway::components::electrical {

class ZDiode : public domains::electrical::OnePort {
 public:
  ZDiode();
  void configure(const model::ParameterEvaluator& value) override;
  void equations(model::Equations& eq) const override;

 private:
  model::Expr Ids, Vt, Maxexp, R, Bv, Ibv, Nbv;
  std::optional<ConditionalHeatPort> heat_;
};

}  // namespace causeway::components::electrical
