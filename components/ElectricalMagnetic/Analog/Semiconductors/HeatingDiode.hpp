#pragma once
// ElectricalMagnetic.Analog.Semiconductors.HeatingDiode: simple diode with a
// parallel ohmic resistance and a heat port whose temperature sets the
// thermal voltage and the saturation current (MSL 4.0, with the
// ConditionalHeatPort(useHeatPort = true)).
//   connectors  p, n (Pin); heatPort (HeatPort_a) if useHeatPort
//   parameters  Ids    [A]   = 1e-6     saturation current
//               Maxexp       = 15       max. exponent for linear continuation
//               R      [Ohm] = 1e8      parallel ohmic resistance
//               EG           = 1.11     activation energy (in eV)
//               N            = 1        emission coefficient
//               TNOM   [K]   = 300.15   parameter measurement temperature
//               XTI          = 3        temperature exponent of saturation current
//               useHeatPort  = true     false: no heat port, the device is at T
//               T      [K]   = 293.15   fixed device temperature if useHeatPort = false
//   variables   v [V], i [A] (OnePort); vt_t [V]; id; LossPower [W]; T_heatPort [K]
//   equations   OnePort, and
//               vt_t = k*T_heatPort/q
//               id = exlin(v/(N*vt_t), Maxexp) - 1
//               i = Ids*id*(T_heatPort/TNOM)^(XTI/N)*exp((T_heatPort/TNOM - 1)*EG/(N*vt_t)) + v/R
//               LossPower = i*v
//               T_heatPort = heatPort.T;  heatPort.Q_flow = -LossPower   (useHeatPort)
//               T_heatPort = T                                        (otherwise)
//   with exlin(x, Maxexp) = if x > Maxexp then exp(Maxexp)*(1 + x - Maxexp) else exp(x)
//   (continuous with its first derivative), k = 1.380649e-23 J/K and
//   q = 1.602176634e-19 C (Modelica.Constants, exact in the 2019 SI).
// MSL's protected helpers htemp (= T_heatPort), aux and auxp are inlined.
#include <optional>

#include "components/ElectricalMagnetic/Analog/Interfaces/ConditionalHeatPort.hpp"
#include "domains/electrical/OnePort.hpp"

namespace causeway::components::electrical {

class HeatingDiode : public domains::electrical::OnePort {
 public:
  HeatingDiode();
  void configure(const model::ParameterEvaluator& value) override;
  void equations(model::Equations& eq) const override;

 private:
  model::Expr Ids, Maxexp, R, EG, N, TNOM, XTI, vt_t, id;
  std::optional<ConditionalHeatPort> heat_;  // declared after id, which precedes LossPower
};

}  // namespace causeway::components::electrical
