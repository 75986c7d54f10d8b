#pragma once
// ElectricalMagnetic.Analog.Semiconductors.PMOS: simple PMOS transistor with
// heating port (MSL 4.0).
//   connectors  D (drain), G (gate), S (source), B (bulk) (Pin); heatPort if useHeatPort
//   parameters  W    [m]    = 20e-6       width
//               L    [m]    = 6e-6        length
//               Beta [A/V2] = 0.0105e-3   transconductance parameter
//               Vt   [V]    = -1          zero bias threshold voltage
//               K2          = 0.41        bulk threshold parameter
//               K5          = 0.839       reduction of pinch-off region
//               dW   [m]    = -2.5e-6     narrowing of channel
//               dL   [m]    = -2.1e-6     shortening of channel
//               RDS  [Ohm]  = 1e7         drain-source resistance
//               useTemperatureDependency = false; Tnom [K] = 300.15;
//               kvt = -2.9e-3, kk2 = 6.2e-4 (fitting parameters for Vt, K2)
//               useHeatPort = useTemperatureDependency, T [K] = 293.15 (ConditionalHeatPort)
//   variables   LossPower [W]; MSL's v, uds, ubs, ugst, ud, us, id, gds, beta_t, vt_t, k2_t
//   equations   mos_transistor.hpp (MSL's PMOS equations): ud, us = the lower,
//               the higher of D.v and S.v; ubs = if B.v < us then 0 else B.v - us;
//               id = if ugst >= 0 then uds*gds
//                    else if ugst < uds then -v*uds*(ugst - uds/2) + uds*gds
//                    else -v*ugst^2/2 + uds*gds;
//               D.i = if D.v > S.v then -id else id, S.i = -D.i, G.i = B.i = 0
#include "components/ElectricalMagnetic/Analog/Semiconductors/mos_transistor.hpp"

namespace causeway::components::electrical {

class PMOS : public MosTransistor {
 public:
  PMOS()
      : MosTransistor(Channel::P, {.W = 20e-6,
                                   .L = 6e-6,
                                   .Beta = 0.0105e-3,
                                   .Vt = -1.0,
                                   .K2 = 0.41,
                                   .K5 = 0.839,
                                   .dW = -2.5e-6,
                                   .dL = -2.1e-6,
                                   .RDS = 1e7,
                                   .kvt = -2.9e-3,
                                   .kk2 = 6.2e-4}) {}
};

}  // namespace causeway::components::electrical
