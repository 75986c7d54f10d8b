// Registers the magnetic connectors and partial models under
// ElectricalMagnetic.Magnetic.FluxTubes.Interfaces.
#include "core/model/registry.hpp"
#include "domains/magnetic/MagneticPort.hpp"
#include "domains/magnetic/TwoPort.hpp"

namespace causeway::domains::magnetic {

CAUSEWAY_COMPONENT(MagneticPort, "ElectricalMagnetic.Magnetic.FluxTubes.Interfaces.MagneticPort",
                   "Magnetic port: magnetic potential V_m [A], magnetic flux Phi [Wb] into the "
                   "component");
CAUSEWAY_COMPONENT(PositiveMagneticPort,
                   "ElectricalMagnetic.Magnetic.FluxTubes.Interfaces.PositiveMagneticPort",
                   "Positive magnetic port (a MagneticPort)");
CAUSEWAY_COMPONENT(NegativeMagneticPort,
                   "ElectricalMagnetic.Magnetic.FluxTubes.Interfaces.NegativeMagneticPort",
                   "Negative magnetic port (a MagneticPort)");
CAUSEWAY_PARTIAL(TwoPortElementary,
                 "ElectricalMagnetic.Magnetic.FluxTubes.Interfaces.TwoPortElementary",
                 "Two magnetic ports port_p and port_n, no equations");
CAUSEWAY_PARTIAL(TwoPort, "ElectricalMagnetic.Magnetic.FluxTubes.Interfaces.TwoPort",
                 "Two magnetic ports with one flux: V_m = port_p.V_m - port_n.V_m, "
                 "Phi = port_p.Phi, 0 = port_p.Phi + port_n.Phi");

}  // namespace causeway::domains::magnetic
