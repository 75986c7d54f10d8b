// Registers the translational connectors and partial models under
// Mechanics.Translational.Interfaces.
#include "core/model/registry.hpp"
#include "domains/mechanics/translational/Flange.hpp"
#include "domains/mechanics/translational/PartialCompliant.hpp"
#include "domains/mechanics/translational/PartialForce.hpp"
#include "domains/mechanics/translational/PartialRigid.hpp"
#include "domains/mechanics/translational/PartialSensors.hpp"

namespace causeway::domains::translational {

CAUSEWAY_COMPONENT(Flange, "Mechanics.Translational.Interfaces.Flange",
                   "Translational flange: position s [m], cut force f [N] into the component");
CAUSEWAY_COMPONENT(Flange_a, "Mechanics.Translational.Interfaces.Flange_a",
                   "Translational flange (left, a Flange)");
CAUSEWAY_COMPONENT(Flange_b, "Mechanics.Translational.Interfaces.Flange_b",
                   "Translational flange (right, a Flange)");
CAUSEWAY_PARTIAL(PartialTwoFlanges, "Mechanics.Translational.Interfaces.PartialTwoFlanges",
                 "Component with two translational flanges flange_a and flange_b");
CAUSEWAY_PARTIAL(PartialCompliant, "Mechanics.Translational.Interfaces.PartialCompliant",
                 "Compliant connection of two flanges: s_rel = flange_b.s - flange_a.s, "
                 "flange_b.f = f = -flange_a.f");
CAUSEWAY_PARTIAL(PartialCompliantWithRelativeStates,
                 "Mechanics.Translational.Interfaces.PartialCompliantWithRelativeStates",
                 "Compliant connection with s_rel and v_rel = der(s_rel) as preferred states");
CAUSEWAY_PARTIAL(PartialRigid, "Mechanics.Translational.Interfaces.PartialRigid",
                 "Rigid connection of two flanges at distance L: flange_a.s = s - L/2, "
                 "flange_b.s = s + L/2");
CAUSEWAY_PARTIAL(PartialElementaryOneFlangeAndSupport2,
                 "Mechanics.Translational.Interfaces.PartialElementaryOneFlangeAndSupport2",
                 "One flange with a fixed support (useSupport = false): s = flange.s");
CAUSEWAY_PARTIAL(PartialForce, "Mechanics.Translational.Interfaces.PartialForce",
                 "Force acting at the flange: f = flange.f");
CAUSEWAY_PARTIAL(PartialAbsoluteSensor, "Mechanics.Translational.Interfaces.PartialAbsoluteSensor",
                 "Sensor of an absolute quantity at one flange: 0 = flange.f");
CAUSEWAY_PARTIAL(PartialRelativeSensor, "Mechanics.Translational.Interfaces.PartialRelativeSensor",
                 "Sensor between two flanges: 0 = flange_a.f + flange_b.f");

}  // namespace causeway::domains::translational
