#include "components/ElectricalMagnetic/Analog/Ideal/IdealOpeningSwitch.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

IdealOpeningSwitch::IdealOpeningSwitch() : control(connector<domains::blocks::BooleanInput>("control")) {
  Ron = parameter("Ron", "Ohm", 1e-5, "Closed switch resistance");
  Goff = parameter("Goff", "S", 1e-5, "Opened switch conductance");
  s = variable("s", "1", {.start = 0.0, .description = "Auxiliary variable"});
}

void IdealOpeningSwitch::equations(model::Equations& eq) const {
  OnePort::equations(eq);
  eq.add(v == s * if_then_else(control.value, 1.0, Ron));
  eq.add(i == s * if_then_else(control.value, Goff, 1.0));
}

CAUSEWAY_COMPONENT(IdealOpeningSwitch, "ElectricalMagnetic.Analog.Ideal.IdealOpeningSwitch",
                   "Ideal opener: open while control is true");

}  // namespace causeway::components::electrical
