#pragma once
// ElectricalMagnetic.Analog.Ideal.IdealizedOpAmpLimited: idealized operational
// amplifier with limitation (MSL 4.0), with useSupply = false: the limits are
// the parameters Vps, Vns (an implicit internal supply).
//   connectors  in_p (PositivePin), in_n (NegativePin): input port; out (PositivePin): output
//   parameters  V0        = 15000  no-load amplification
//               Vps [V]   = +15    positive supply voltage
//               Vns [V]   = -15    negative supply voltage
//   variables   vps = Vps, vns = Vns [V]; v_in = in_p.v - in_n.v, v_out = out.v [V];
//               p_in = in_p.v*in_p.i + in_n.v*in_n.i, p_out = out.v*out.i,
//               p_s = -(p_in + p_out) [W]; i_s = p_s/(vps - vns) [A];
//               s (curve parameter, start 0)
//   equations   in_p.i = 0, in_n.i = 0, and MSL's limited characteristic
//                 v_out = if V0*v_in > vps then vps else if V0*v_in < vns then vns else V0*v_in
//               stated as an ideal curve (as IdealDiode; MSL 3.2's IdealOpAmpLimited):
//                 v_out = if s > 1 then vps else if s < -1 then vns
//                         else (vps - vns)/2*s + (vps + vns)/2
//                 v_in  = v_out/V0 + (if s > 1 then s - 1 else if s < -1 then s + 1 else 0)
// Both equations hold in every region, so reaching a limit changes no
// structure: s = +-1 are state events (MSL's strict noEvent form would give
// Newton a kink instead). MSL's strict and homotopyType (initialization aids
// that leave the characteristic as it is) and the supply pins s_p, s_n of
// useSupply = true are not offered.
#include "core/model/component.hpp"
#include "domains/electrical/Pin.hpp"

namespace causeway::components::electrical {

class IdealizedOpAmpLimited : public model::Component {
 public:
  IdealizedOpAmpLimited();
  void equations(model::Equations& eq) const override;

 private:
  domains::electrical::PositivePin& in_p;
  domains::electrical::NegativePin& in_n;
  domains::electrical::PositivePin& out;
  model::Expr V0, Vps, Vns, vps, vns, v_in, v_out, p_in, p_out, p_s, i_s, s;
};

}  // namespace causeway::components::electrical
