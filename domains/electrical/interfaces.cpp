// Registers the electrical connectors and partial models under
// ElectricalMagnetic.Analog.Interfaces.
#include "core/model/registry.hpp"
#include "domains/electrical/OnePort.hpp"
#include "domains/electrical/Pin.hpp"

namespace causeway::domains::electrical {

CAUSEWAY_COMPONENT(Pin, "ElectricalMagnetic.Analog.Interfaces.Pin",
                   "Electrical pin: potential v [V], current i [A] into the component");
CAUSEWAY_COMPONENT(PositivePin, "ElectricalMagnetic.Analog.Interfaces.PositivePin",
                   "Positive electrical pin (a Pin)");
CAUSEWAY_COMPONENT(NegativePin, "ElectricalMagnetic.Analog.Interfaces.NegativePin",
                   "Negative electrical pin (a Pin)");
CAUSEWAY_PARTIAL(OnePort, "ElectricalMagnetic.Analog.Interfaces.OnePort",
                 "Two pins with one current: v = p.v - n.v, i = p.i, p.i + n.i = 0");
CAUSEWAY_PARTIAL(TwoPin, "ElectricalMagnetic.Analog.Interfaces.TwoPin",
                 "Two pins with the voltage between them: v = p.v - n.v");

}  // namespace causeway::domains::electrical
