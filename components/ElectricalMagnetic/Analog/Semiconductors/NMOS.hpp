#pragma once
// ElectricalMagnetic.Analog.Semiconductors.NMOS: simple NMOS transistor with
// heating port (MSL 4.0).
//   connectors  D (drain), G (gate), S (source), B (bulk) (Pin); heatPort if useHeatPort
//   parameters  W    [m]    = 20e-6      width
//               L    [m]    = 6e-6       length
//               Beta [A/V2] = 0.041e-3   transconductance parameter
//               Vt   [V]    = 0.8        zero bias threshold voltage
//               K2          = 1.144      bulk threshold parameter
//               K5          = 0.7311     reduction of pinch-off region
//               dW   [m]    = -2.5e-6    narrowing of channel
//               dL   [m]    = -1.5e-6    shortening of channel
//               RDS  [Ohm]  = 1e7        drain-source resistance
//               useTemperatureDependency = false; Tnom [K] = 300.15;
//               kvt = -6.96e-3, kk2 = 6e-4 (fitting parameters for Vt, K2)
//               useHeatPort = useTemperatureDependency, T [K] = 293.15 (ConditionalHeatPort)
//   variables   LossPower [W]; MSL's v, uds, ubs, ugst, ud, us, id, gds, beta_t, vt_t, k2_t
//   equations   mos_transistor.hpp (MSL's NMOS equations):
//               id = if ugst <= 0 then uds*gds
//                    else if ugst > uds then v*uds*(ugst - uds/2) + uds*gds
//                    else v*ugst^2/2 + uds*gds,
//               ugst = (G.v - us - Vt + K2*ubs)*K5, v = Beta*(W + dW)/(L + dL);
//               D.i = +-id, S.i = -D.i, G.i = B.i = 0, LossPower = D.i*(D.v - S.v)
#include "components/ElectricalMagnetic/Analog/Semiconductors/mos_transistor.hpp"

namespace causeway::components::electrical {

class NMOS : public MosTransistor {
 public:
  NMOS()
      : MosTransistor(Channel::N, {.W = 20e-6,
                                   .L = 6e-6,
                                   .Beta = 0.041e-3,
                                   .Vt = 0.8,
                                   .K2 = 1.144,
                                   .K5 = 0.7311,
                                   .dW = -2.5e-6,
                                   .dL = -1.5e-6,
                                   .RDS = 1e7,
                                   .kvt = -6.96e-3,
                                   .kk2 = 6e-4}) {}
};

}  // namespace causeway::components::electrical
