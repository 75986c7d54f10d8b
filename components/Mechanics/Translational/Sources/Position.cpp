#include "components/Mechanics/Translational/Sources/Position.hpp"

#include <numbers>

#include "core/model/registry.hpp"
#include "domains/blocks/RealSignal.hpp"
#include "domains/mechanics/signals.hpp"

namespace causeway::components::translational {

Position::Position() {
  boolean_parameter(
      "exact", false,
      "Is true/false for exact treatment/filtering of the input signal, respectively");
  exact_parameter = find_parameter("exact");
  f_crit = parameter("f_crit", "Hz", 50.0,
                     "If exact=false, critical frequency of filter to filter input signal");
  w_crit = add_parameter("w_crit", "rad/s", 2.0 * std::numbers::pi * f_crit, "Critical frequency")
               .expr();
  v = variable(
      "v", "m/s",
      {.start = 0.0, .description = "If exact=false, absolute velocity of flange else dummy"});
  a = variable(
      "a", "m/s2",
      {.start = 0.0, .description = "If exact=false, absolute acceleration of flange else dummy"});
  s_ref = domains::mechanics::describe_signal(connector<domains::blocks::RealInput>("s_ref"), "m",
                                              "Reference position of flange as input signal");
}

void Position::equations(model::Equations& eq) const {
  PartialElementaryOneFlangeAndSupport2::equations(eq);
  if (domains::mechanics::structural_boolean(*exact_parameter, path())) {
    eq.add(s == s_ref);
    eq.add(v == 0.0);
    eq.add(a == 0.0);
    return;
  }
  constexpr double af = 1.3617;  // s coefficient of the Bessel filter (MSL)
  constexpr double bf = 0.6180;  // s*s coefficient of the Bessel filter (MSL)
  eq.add(v == der(s));
  eq.add(a == der(v));
  eq.add(a == ((s_ref - s) * w_crit - af * v) * (w_crit / bf));
}

CAUSEWAY_COMPONENT(Position, "Mechanics.Translational.Sources.Position",
                   "Forced movement of a flange according to a reference position s_ref");

}  // namespace causeway::components::translational
