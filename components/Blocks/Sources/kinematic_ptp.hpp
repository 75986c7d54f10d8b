#pragma once
// The point-to-point path of Blocks.Sources.KinematicPTP and KinematicPTP2
// (MSL 4.0), for one axis: a path parameter s going from 0 to 1 as fast as
// the maximum velocity and acceleration allow, in an acceleration phase, a
// constant-velocity phase (absent when the distance is too short: noWphase)
// and a deceleration phase. The axis moves q_begin + deltaq*s.
#include "core/symbolic/expr.hpp"

namespace causeway::components::blocks {

struct PathProfile {
  symbolic::Expr s, sd, sdd;  // path parameter and its first two time derivatives
};

// MSL's equations with nout = 1: sd_max = qd_max/|deltaq|, sdd_max = qdd_max/|deltaq|,
// Ta1 = sqrt(1/sdd_max), Ta2 = sd_max/sdd_max, noWphase = Ta2 >= Ta1,
// Tv = if noWphase then Ta1 else 1/sd_max, Te = if noWphase then 2*Ta1 else Tv + Ta2;
// no motion (s = sd = sdd = 0) when 1/sd_max or 1/sdd_max is below 10*eps.
PathProfile kinematic_ptp_path(const symbolic::Expr& deltaq, const symbolic::Expr& qd_max,
                               const symbolic::Expr& qdd_max, const symbolic::Expr& startTime);

}  // namespace causeway::components::blocks
