#include "components/ElectricalMagnetic/Analog/Interfaces/ConditionalHeatPort.hpp"

namespace causeway::components::electrical {

ConditionalHeatPort::ConditionalHeatPort(model::Component& owner, const model::Expr& T_default,
                                         bool T_final, Kind kind)
    : owner_(owner), kind_(kind), port_(owner) {
  if (kind == Kind::Heating) owner.find_parameter("useHeatPort")->binding = model::Expr(1.0);
  T_ = T_final ? T_default
               : owner.add_parameter("T", "K", T_default,
                                     "Fixed device temperature if useHeatPort = false")
                     .expr();
  loss_power_ =
      owner.add_variable("LossPower", "W", {.description = "Loss power leaving component via heatPort"})
          .expr();
}

void ConditionalHeatPort::configure(const model::ParameterEvaluator& value) {
  port_.configure(value);
  if (!port_.enabled() && kind_ == Kind::Conditional) {
    T_heatPort_ = owner_.add_parameter("T_heatPort", "K", T_, "Temperature of heatPort (= T)").expr();
    return;
  }
  // A room-temperature guess: the start of 0 K would put a temperature
  // dependent device at a far-off operating point.
  T_heatPort_ = owner_
                    .add_variable("T_heatPort", "K",
                                  {.start = 293.15, .description = "Temperature of heatPort"})
                    .expr();
}

void ConditionalHeatPort::equations(model::Equations& eq) const {
  if (!port_.enabled()) {
    if (kind_ == Kind::Heating) eq.add(T_heatPort_ == T_);
    return;
  }
  eq.add(T_heatPort_ == port_.port()->T);
  port_.equations(eq, loss_power_);
}

}  // namespace causeway::components::electrical
