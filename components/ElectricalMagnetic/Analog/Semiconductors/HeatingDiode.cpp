#include "components/ElectricalMagnetic/Analog/Semiconductors/HeatingDiode.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {
namespace {

constexpr double kBoltzmann = 1.380649e-23;            // J/K, Modelica.Constants.k
constexpr double kElementaryCharge = 1.602176634e-19;  // C, Modelica.Constants.q

// MSL Semiconductors.exlin: exp(x), continued linearly (value and slope
// continuous) above Maxexp so that large forward voltages cannot overflow.
// A relation inside a Modelica function generates no event, hence noEvent.
model::Expr exlin(const model::Expr& x, const model::Expr& Maxexp) {
  using namespace symbolic;
  return if_then_else(no_event(greater(x, Maxexp)), exp(Maxexp) * (1.0 + x - Maxexp), exp(x));
}

}  // namespace

HeatingDiode::HeatingDiode() {
  Ids = parameter("Ids", "A", 1e-6, "Saturation current");
  Maxexp = parameter("Maxexp", "", 15.0, "Max. exponent for linear continuation");
  R = parameter("R", "Ohm", 1e8, "Parallel ohmic resistance");
  EG = parameter("EG", "", 1.11, "Activation energy (in eV)");
  N = parameter("N", "", 1.0, "Emission coefficient");
  TNOM = parameter("TNOM", "K", 300.15, "Parameter measurement temperature");
  XTI = parameter("XTI", "", 3.0, "Temperature exponent of saturation current");
  vt_t = variable("vt_t", "V", {.description = "Temperature voltage (= k*T_heatPort/q)"});
  id = variable("id", "A", {.description = "Diode current (MSL: exlin(v/(N*vt_t)) - 1, unit A)"});
  // MSL: extends ConditionalHeatPort(useHeatPort = true), T = 293.15
  heat_.emplace(*this, model::Expr(293.15), /*T_final=*/false, ConditionalHeatPort::Kind::Heating);
}

void HeatingDiode::configure(const model::ParameterEvaluator& value) { heat_->configure(value); }

void HeatingDiode::equations(model::Equations& eq) const {
  const model::Expr& T_heatPort = heat_->T_heatPort();
  OnePort::equations(eq);
  eq.add(vt_t == kBoltzmann * T_heatPort / kElementaryCharge);
  eq.add(id == exlin(v / (N * vt_t), Maxexp) - 1.0);
  model::Expr activation = exp((T_heatPort / TNOM - 1.0) * EG / (N * vt_t));
  eq.add(i == Ids * id * pow(T_heatPort / TNOM, XTI / N) * activation + v / R);
  eq.add(heat_->LossPower() == i * v);
  heat_->equations(eq);
}

CAUSEWAY_COMPONENT(HeatingDiode, "ElectricalMagnetic.Analog.Semiconductors.HeatingDiode",
                   "Simple diode with heating port: i = Ids*(exp(v/(N*vt_t)) - 1)*(temperature "
                   "scaling) + v/R, vt_t = k*heatPort.T/q, heatPort.Q_flow = -v*i");

}  // namespace causeway::components::electrical
