#include "components/ElectricalMagnetic/Analog/Semiconductors/mos_transistor.hpp"

#include "components/ElectricalMagnetic/Analog/Ideal/ideal_curve.hpp"

namespace causeway::components::electrical {

using symbolic::Expr;

MosTransistor::MosTransistor(Channel channel, const MosDefaults& d)
    : channel_(channel),
      D(connector<domains::electrical::Pin>("D")),
      G(connector<domains::electrical::Pin>("G")),
      S(connector<domains::electrical::Pin>("S")),
      B(connector<domains::electrical::Pin>("B")) {
  W = parameter("W", "m", d.W, "Width");
  L = parameter("L", "m", d.L, "Length");
  Beta = parameter("Beta", "A/V2", d.Beta, "Transconductance parameter");
  Vt = parameter("Vt", "V", d.Vt, "Zero bias threshold voltage");
  K2 = parameter("K2", "1", d.K2, "Bulk threshold parameter");
  K5 = parameter("K5", "1", d.K5, "Reduction of pinch-off region");
  dW = parameter("dW", "m", d.dW, "Narrowing of channel");
  dL = parameter("dL", "m", d.dL, "Shortening of channel");
  RDS = parameter("RDS", "Ohm", d.RDS, "Drain-Source-Resistance");
  useTemperatureDependency =
      boolean_parameter("useTemperatureDependency", false,
                        "= true, if parameters Beta, K2 and Vt depend on temperature");
  Tnom = parameter("Tnom", "K", 300.15, "Parameter measurement temperature");
  kvt = parameter("kvt", "1", d.kvt, "Fitting parameter for Vt");
  kk2 = parameter("kk2", "1", d.kk2, "Fitting parameter for K2");
  v = variable("v", "A/V2", {.description = "Beta_t*(W + dW)/(L + dL)"});
  uds = variable("uds", "V", {.description = "Drain-source voltage, drain the outer pin"});
  ubs = variable("ubs", "V", {.description = "Bulk-source voltage, 0 when not forward"});
  ugst = variable("ugst", "V", {.description = "Gate voltage above threshold, times K5"});
  ud = variable("ud", "V", {.description = "Potential of the pin acting as drain"});
  us = variable("us", "V", {.description = "Potential of the pin acting as source"});
  id = variable("id", "A", {.description = "Drain current from ud to us"});
  gds = variable("gds", "S", {.description = "Drain-source conductance 1/RDS"});
  beta_t = variable("beta_t", "A/V2", {.description = "Beta at the device temperature"});
  vt_t = variable("vt_t", "V", {.description = "Vt at the device temperature"});
  k2_t = variable("k2_t", "1", {.description = "K2 at the device temperature"});
  // MSL: extends ConditionalHeatPort(useHeatPort=useTemperatureDependency), T = 293.15
  heat_.emplace(*this, Expr(293.15));
  find_parameter("useHeatPort")->binding = useTemperatureDependency;
}

void MosTransistor::configure(const model::ParameterEvaluator& value) {
  temperature_dependent_ = value(useTemperatureDependency) != 0.0;
  heat_->configure(value);
}

void MosTransistor::equations(model::Equations& eq) const {
  const bool n_channel = channel_ == Channel::N;
  const Expr T = heat_->T_heatPort();
  eq.add(gds == if_then_else(logical_and(less(RDS, 1e-20), greater(RDS, -1e-20)), 1e20, 1.0 / RDS));
  eq.add(v == beta_t * (W + dW) / (L + dL));
  // NMOS: the drain is the higher pin unless D.v < S.v; PMOS: the lower unless D.v > S.v.
  const Expr reversed = no_event(n_channel ? less(D.v, S.v) : greater(D.v, S.v));
  eq.add(ud == if_then_else(reversed, S.v, D.v));
  eq.add(us == if_then_else(reversed, D.v, S.v));
  eq.add(uds == ud - us);
  eq.add(ubs ==
         if_then_else(no_event(n_channel ? greater(B.v, us) : less(B.v, us)), 0.0, B.v - us));
  eq.add(ugst == (G.v - us - vt_t + k2_t * ubs) * K5);
  const Expr sign = n_channel ? Expr(1.0) : Expr(-1.0);
  const Expr off = no_event(n_channel ? less_equal(ugst, 0.0) : greater_equal(ugst, 0.0));
  const Expr linear = no_event(n_channel ? greater(ugst, uds) : less(ugst, uds));
  eq.add(id == if_then_else(off, uds * gds,
                            if_then_else(linear, sign * v * uds * (ugst - uds / 2.0) + uds * gds,
                                         sign * v * ugst * ugst / 2.0 + uds * gds)));
  // useTemperatureDependency is structural here (MSL: Evaluate=true).
  eq.add(beta_t == (temperature_dependent_ ? Beta * pow(T / Tnom, -1.5) : Beta));
  eq.add(vt_t == (temperature_dependent_ ? Vt * (1.0 + (T - Tnom) * kvt) : Vt));
  eq.add(k2_t == (temperature_dependent_ ? K2 * (1.0 + (T - Tnom) * kk2) : K2));
  eq.add(G.i == 0.0);
  eq.add(D.i == if_then_else(reversed, -id, id));
  eq.add(S.i == if_then_else(reversed, id, -id));
  eq.add(B.i == 0.0);
  heat_->equations(eq);
  eq.add(heat_->LossPower() == D.i * (D.v - S.v));
}

}  // namespace causeway::components::electrical
