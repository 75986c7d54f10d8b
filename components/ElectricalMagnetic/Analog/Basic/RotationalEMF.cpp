#include "components/ElectricalMagnetic/Analog/Basic/RotationalEMF.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

RotationalEMF::RotationalEMF() : flange(connector<domains::rotational::Flange_b>("flange")) {
  k = parameter("k", "N.m/A", 1.0, "Transformation coefficient");
  phi = variable("phi", "rad",
                 {.description = "Angle of shaft flange with respect to support "
                                 "(= flange.phi - support.phi)"});
  w = variable("w", "rad/s", {.description = "Angular velocity of flange relative to support"});
}

void RotationalEMF::equations(model::Equations& eq) const {
  OnePort::equations(eq);
  eq.add(phi == flange.phi);
  eq.add(w == der(phi));
  eq.add(k * w == v);
  eq.add(flange.tau == -k * i);
}

CAUSEWAY_COMPONENT(RotationalEMF, "ElectricalMagnetic.Analog.Basic.RotationalEMF",
                   "Electromotoric force (electric/mechanic transformer): k*w = v, "
                   "flange.tau = -k*i");

}  // namespace causeway::components::electrical
