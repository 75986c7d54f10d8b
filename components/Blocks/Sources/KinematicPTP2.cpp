#include "components/Blocks/Sources/KinematicPTP2.hpp"

#include "components/Blocks/Sources/kinematic_ptp.hpp"
#include "core/model/registry.hpp"
#include "domains/blocks/RealSignal.hpp"

namespace causeway::components::blocks {

KinematicPTP2::KinematicPTP2()
    : q(connector<domains::blocks::RealOutput>("q").value),
      qd(connector<domains::blocks::RealOutput>("qd").value),
      qdd(connector<domains::blocks::RealOutput>("qdd").value) {
  q_begin = parameter("q_begin", "", 0.0, "Start position");
  q_end = parameter("q_end", "", 1.0, "End position");
  qd_max = parameter("qd_max", "", 1.0, "Maximum velocities der(q)");
  qdd_max = parameter("qdd_max", "", 1.0, "Maximum accelerations der(qd)");
  startTime = parameter("startTime", "s", 0.0, "Time instant at which movement starts");
}

void KinematicPTP2::equations(model::Equations& eq) const {
  model::Expr deltaq = q_end - q_begin;
  PathProfile path = kinematic_ptp_path(deltaq, qd_max, qdd_max, startTime);
  eq.add(q == q_begin + deltaq * path.s);
  eq.add(qd == deltaq * path.sd);
  eq.add(qdd == deltaq * path.sdd);
}

CAUSEWAY_COMPONENT(KinematicPTP2, "Blocks.Sources.KinematicPTP2",
                   "Move as fast as possible from q_begin to q_end within given kinematic "
                   "constraints; outputs q, qd, qdd");

}  // namespace causeway::components::blocks
