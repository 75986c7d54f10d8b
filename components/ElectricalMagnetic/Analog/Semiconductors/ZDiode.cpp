#include "components/ElectricalMagnetic/Analog/Semiconductors/ZDiode.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

ZDiode::ZDiode() {
  Ids = parameter("Ids", "A", 1e-6, "Saturation current");
  Vt = parameter("Vt", "V", 0.04, "Voltage equivalent of temperature (kT/qn)");
  Maxexp = parameter("Maxexp", "1", 30.0, "Max. exponent for linear continuation");
  R = parameter("R", "Ohm", 1e8, "Parallel ohmic resistance");
  Bv = parameter("Bv", "V", 5.1, "Breakthrough voltage = Zener- or Z-voltage");
  Ibv = parameter("Ibv", "A", 0.7, "Breakthrough knee current");
  Nbv = parameter("Nbv", "1", 0.74, "Breakthrough emission coefficient");
  heat_.emplace(*this, model::Expr(293.15));  // MSL: ConditionalHeatPort(T=293.15)
}

void ZDiode::configure(const model::ParameterEvaluator& value) { heat_->configure(value); }

void ZDiode::equations(model::Equations& eq) const {
  OnePort::equations(eq);
  const model::Expr forward_linear = Ids * (exp(Maxexp) * (1.0 + v / Vt - Maxexp) - 1.0) + v / R;
  const model::Expr breakdown_linear =
      -Ids - Ibv * exp(Maxexp) * (1.0 - (v + Bv) / (Nbv * Vt) - Maxexp) + v / R;
  const model::Expr exponential =
      Ids * (exp(v / Vt) - 1.0) - Ibv * exp(-(v + Bv) / (Nbv * Vt)) + v / R;
  eq.add(i == if_then_else(no_event(greater(v, Maxexp * Vt)), forward_linear,
                           if_then_else(no_event(less(v + Bv, -Maxexp * (Nbv * Vt))),
                                        breakdown_linear, exponential)));
  heat_->equations(eq);
  eq.add(heat_->LossPower() == v * i);
}

CAUSEWAY_COMPONENT(ZDiode, "ElectricalMagnetic.Analog.Semiconductors.ZDiode",
                   "Zener diode with 3 working areas: i = Ids*(exp(v/Vt) - 1) - "
                   "Ibv*exp(-(v + Bv)/(Nbv*Vt)) + v/R, linearly continued beyond Maxexp");

}  // namespace causeway::components::electrical
