#include "components/Blocks/Sources/KinematicPTP.hpp"

#include "components/Blocks/Sources/kinematic_ptp.hpp"
#include "core/model/registry.hpp"

namespace causeway::components::blocks {

KinematicPTP::KinematicPTP() {
  deltaq = parameter("deltaq", "", 1.0, "Distance to move");
  qd_max = parameter("qd_max", "", 1.0, "Maximum velocities der(q)");
  qdd_max = parameter("qdd_max", "", 1.0, "Maximum accelerations der(qd)");
  startTime = parameter("startTime", "s", 0.0, "Time instant at which movement starts");
}

void KinematicPTP::equations(model::Equations& eq) const {
  eq.add(y == deltaq * kinematic_ptp_path(deltaq, qd_max, qdd_max, startTime).sdd);
}

CAUSEWAY_COMPONENT(KinematicPTP, "Blocks.Sources.KinematicPTP",
                   "Move as fast as possible along a distance within given kinematic "
                   "constraints; output: the acceleration");

}  // namespace causeway::components::blocks
