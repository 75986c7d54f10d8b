// Registers the rotational connectors and partial models under
// Mechanics.Rotational.Interfaces.
#include "core/model/registry.hpp"
#include "domains/mechanics/rotational/Flange.hpp"
#include "domains/mechanics/rotational/PartialCompliant.hpp"
#include "domains/mechanics/rotational/PartialSensors.hpp"
#include "domains/mechanics/rotational/PartialTorque.hpp"
#include "domains/mechanics/rotational/PartialTwoFlangesAndSupport.hpp"

namespace causeway::domains::rotational {

CAUSEWAY_COMPONENT(Flange, "Mechanics.Rotational.Interfaces.Flange",
                   "Rotational flange: angle phi [rad], cut torque tau [N.m] into the component");
CAUSEWAY_COMPONENT(Flange_a, "Mechanics.Rotational.Interfaces.Flange_a",
                   "Rotational flange (left, a Flange)");
CAUSEWAY_COMPONENT(Flange_b, "Mechanics.Rotational.Interfaces.Flange_b",
                   "Rotational flange (right, a Flange)");
CAUSEWAY_PARTIAL(PartialTwoFlanges, "Mechanics.Rotational.Interfaces.PartialTwoFlanges",
                 "Component with two rotational flanges flange_a and flange_b");
CAUSEWAY_PARTIAL(PartialCompliant, "Mechanics.Rotational.Interfaces.PartialCompliant",
                 "Compliant connection of two flanges: phi_rel = flange_b.phi - flange_a.phi, "
                 "flange_b.tau = tau = -flange_a.tau");
CAUSEWAY_PARTIAL(PartialCompliantWithRelativeStates,
                 "Mechanics.Rotational.Interfaces.PartialCompliantWithRelativeStates",
                 "Compliant connection with phi_rel and w_rel = der(phi_rel) as preferred states");
CAUSEWAY_PARTIAL(PartialElementaryOneFlangeAndSupport2,
                 "Mechanics.Rotational.Interfaces.PartialElementaryOneFlangeAndSupport2",
                 "One flange with a fixed support (useSupport = false)");
CAUSEWAY_PARTIAL(PartialTorque, "Mechanics.Rotational.Interfaces.PartialTorque",
                 "Torque acting at the flange: phi = flange.phi");
CAUSEWAY_PARTIAL(PartialElementaryTwoFlangesAndSupport2,
                 "Mechanics.Rotational.Interfaces.PartialElementaryTwoFlangesAndSupport2",
                 "Two flanges with a fixed housing (useSupport = false)");
CAUSEWAY_PARTIAL(PartialElementaryRotationalToTranslational,
                 "Mechanics.Rotational.Interfaces.PartialElementaryRotationalToTranslational",
                 "Rotational flangeR and translational flangeT with fixed supports");
CAUSEWAY_PARTIAL(PartialAbsoluteSensor, "Mechanics.Rotational.Interfaces.PartialAbsoluteSensor",
                 "Sensor of an absolute quantity at one flange: 0 = flange.tau");
CAUSEWAY_PARTIAL(PartialRelativeSensor, "Mechanics.Rotational.Interfaces.PartialRelativeSensor",
                 "Sensor between two flanges: 0 = flange_a.tau + flange_b.tau");

}  // namespace causeway::domains::rotational
