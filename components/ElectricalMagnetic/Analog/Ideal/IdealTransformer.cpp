#include "components/ElectricalMagnetic/Analog/Ideal/IdealTransformer.hpp"

#include "core/model/registry.hpp"

namespace causeway::components::electrical {

void IdealTransformer::equations(model::Equations& eq) const {
  TwoPort::equations(eq);
  // considerMagnetization = false
  eq.add(v1 == n * v2);
  eq.add(i2 == -n * i1);
}

CAUSEWAY_COMPONENT(IdealTransformer, "ElectricalMagnetic.Analog.Ideal.IdealTransformer",
                   "Ideal transformer without magnetization: v1 = n*v2, i2 = -n*i1");

}  // namespace causeway::components::electrical
