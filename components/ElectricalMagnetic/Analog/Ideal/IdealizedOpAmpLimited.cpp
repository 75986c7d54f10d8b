#include "components/ElectricalMagnetic/Analog/Ideal/IdealizedOpAmpLimited.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

IdealizedOpAmpLimited::IdealizedOpAmpLimited()
    : in_p(connector<domains::electrical::PositivePin>("in_p")),
      in_n(connector<domains::electrical::NegativePin>("in_n")),
      out(connector<domains::electrical::PositivePin>("out")) {
  V0 = parameter("V0", "", 15000.0, "No-load amplification");
  Vps = parameter("Vps", "V", 15.0, "Positive supply voltage");
  Vns = parameter("Vns", "V", -15.0, "Negative supply voltage");
  vps = variable("vps", "V", {.description = "Positive supply voltage"});
  vns = variable("vns", "V", {.description = "Negative supply voltage"});
  v_in = variable("v_in", "V", {.description = "Input voltage difference"});
  v_out = variable("v_out", "V", {.description = "Output voltage to ground"});
  p_in = variable("p_in", "W", {.description = "Input power"});
  p_out = variable("p_out", "W", {.description = "Output power"});
  p_s = variable("p_s", "W", {.description = "Supply power"});
  i_s = variable("i_s", "A", {.description = "Supply current"});
  s = variable("s", "1",
               {.start = 0.0,
                .description = "Auxiliary variable for the actual position on the "
                               "limited characteristic (|s| <= 1: linear range)"});
}

void IdealizedOpAmpLimited::equations(model::Equations& eq) const {
  using symbolic::Expr;
  eq.add(vps == Vps);  // useSupply = false
  eq.add(vns == Vns);
  eq.add(in_p.i == 0.0);
  eq.add(in_n.i == 0.0);
  eq.add(v_in == in_p.v - in_n.v);
  eq.add(v_out == out.v);
  eq.add(p_in == in_p.v * in_p.i + in_n.v * in_n.i);
  eq.add(p_out == out.v * out.i);
  eq.add(p_s == -(p_in + p_out));
  eq.add(i_s == p_s / (vps - vns));
  // The curve v_out = min(max(V0*v_in, vns), vps), parametrized by s: the
  // linear range maps to -1 <= s <= 1, and beyond it s - 1 (s + 1) is the
  // input voltage in excess of the limit's (scaled by MSL's unitVoltage = 1).
  const Expr upper = greater(s, 1.0), lower = less(s, -1.0);
  eq.add(v_out ==
         if_then_else(upper, vps,
                      if_then_else(lower, vns, (vps - vns) / 2.0 * s + (vps + vns) / 2.0)));
  eq.add(v_in == v_out / V0 + if_then_else(upper, s - 1.0, if_then_else(lower, s + 1.0, 0.0)));
}

CAUSEWAY_COMPONENT(IdealizedOpAmpLimited, "ElectricalMagnetic.Analog.Ideal.IdealizedOpAmpLimited",
                   "Idealized operational amplifier with limitation: in_p.i = in_n.i = 0, "
                   "v_out = V0*v_in limited to [Vns, Vps]");

}  // namespace causeway::components::electrical
