#pragma once
// The simple MOS transistor of MSL 4.0's Semiconductors.NMOS and PMOS
// (Shichman-Hodges form after Spiro 1990), one class for both channels; the
// channel only flips the comparisons and the sign of the drain current.
//   connectors  D (drain), G (gate), S (source), B (bulk) (Pin)
//   parameters  W, L [m], Beta [A/V2], Vt [V], K2, K5, dW, dL [m], RDS [Ohm],
//               useTemperatureDependency = false, Tnom [K] = 300.15, kvt, kk2;
//               ConditionalHeatPort: useHeatPort = useTemperatureDependency, T [K] = 293.15
//   variables   MSL's v, uds, ubs, ugst, ud, us, id, gds, beta_t, vt_t, k2_t; LossPower [W]
//   equations   (NMOS; PMOS with the relations reversed and id negated)
//               gds = if RDS == 0 then 1e20 else 1/RDS (|RDS| < 1e-20 counts as 0)
//               v = beta_t*(W + dW)/(L + dL)
//               ud, us = the higher, the lower of D.v and S.v;  uds = ud - us
//               ubs = if B.v > us then 0 else B.v - us
//               ugst = (G.v - us - vt_t + k2_t*ubs)*K5
//               id = if ugst <= 0 then uds*gds
//                    else if ugst > uds then v*uds*(ugst - uds/2) + uds*gds   (linear region)
//                    else v*ugst^2/2 + uds*gds                                (saturation)
//               G.i = 0;  B.i = 0;  D.i = if D.v < S.v then -id else id;  S.i = -D.i
//               LossPower = D.i*(D.v - S.v)
//               beta_t = Beta*(T_heatPort/Tnom)^-1.5, vt_t = Vt*(1 + (T_heatPort - Tnom)*kvt),
//               k2_t = K2*(1 + (T_heatPort - Tnom)*kk2) if useTemperatureDependency,
//               else Beta, Vt, K2.
// MSL writes the branches as smooth(0, ...): every one is continuous where it
// switches (uds = 0 at D.v = S.v, the regions meet at ugst = 0 and ugst = uds),
// so the relations are noEvent here.
#include <optional>

#include "components/ElectricalMagnetic/Analog/Interfaces/ConditionalHeatPort.hpp"
#include "core/model/component.hpp"
#include "domains/electrical/Pin.hpp"

namespace causeway::components::electrical {

enum class Channel { N, P };

// MSL's default parameter set of each channel.
struct MosDefaults {
  double W, L, Beta, Vt, K2, K5, dW, dL, RDS, kvt, kk2;
};

class MosTransistor : public model::Component {
 public:
  void configure(const model::ParameterEvaluator& value) override;
  void equations(model::Equations& eq) const override;

 protected:
  MosTransistor(Channel channel, const MosDefaults& defaults);

 private:
  Channel channel_;
  domains::electrical::Pin& D;
  domains::electrical::Pin& G;
  domains::electrical::Pin& S;
  domains::electrical::Pin& B;
  model::Expr W, L, Beta, Vt, K2, K5, dW, dL, RDS, useTemperatureDependency, Tnom, kvt, kk2;
  // MSL's protected variables.
  model::Expr v, uds, ubs, ugst, ud, us, id, gds, beta_t, vt_t, k2_t;
  bool temperature_dependent_ = false;
  std::optional<ConditionalHeatPort> heat_;
};

}  // namespace causeway::components::electrical
