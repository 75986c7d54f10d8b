#pragma once
// The stick/slip logic of MSL 4.0's Coulomb friction elements
// (Rotational.Interfaces.PartialFriction; Translational's
// MassWithStopAndFriction.PartialFrictionWithStop is the same logic with the
// stops as guards), shared by Rotational.Components.BearingFriction, Brake and
// Translational.Components.MassWithStopAndFriction (Otter, Elmqvist and
// Mattsson 1999, "Hybrid modeling in Modelica based on the synchronous data
// flow principle", CACSD'99).
//
// Declared in the owner (rotational names; translational in brackets):
//   parameter  w_small [v_small]           relative speed near zero
//   variables  w_relfric [v_relfric], a_relfric  relative speed and acceleration
//              tau0 [f0]                   friction for w_relfric = 0 and forward sliding
//              tau0_max [f0_max]           maximum friction for w_relfric = 0 and locked
//              free (Boolean)              the element is not active
//              sa (unit 1)                 path parameter of the characteristic
//              startForward, startBackward (Boolean, start false)
//              locked (Boolean, start false)
//              mode (Integer, start Unknown = 3): Backward = -1, Stuck = 0,
//                   Forward = 1, Free = 2
// Equations (MSL; allowForward = s < smax - L/2 and allowBackward =
// s > smin + L/2 for the mass with stops, true otherwise):
//   startForward  = pre(mode) == Stuck and allowForward and
//                     (sa > tau0_max or pre(startForward) and sa > tau0)
//                   or pre(mode) == Backward and w_relfric > w_small
//                   or initial() and w_relfric > 0
//   startBackward = pre(mode) == Stuck and allowBackward and
//                     (sa < -tau0_max or pre(startBackward) and sa < -tau0)
//                   or pre(mode) == Forward and w_relfric < -w_small
//                   or initial() and w_relfric < 0
//   locked = not free and not (pre(mode) == Forward or startForward
//                              or pre(mode) == Backward or startBackward)
//   a_relfric = if locked then 0 else if free then sa
//               else if startForward then sa - tau0_max
//               else if startBackward then sa + tau0_max
//               else if pre(mode) == Forward then sa - tau0_max else sa + tau0_max
//   mode = if free then Free else
//          if (pre(mode) == Forward or pre(mode) == Free or startForward)
//             and w_relfric > 0 and allowForward then Forward
//          else if (pre(mode) == Backward or pre(mode) == Free or startBackward)
//             and w_relfric < 0 and allowBackward then Backward else Stuck
// and the owner states its friction torque (force) with friction():
//   tau = if locked then sa else if free then 0 else
//         (if startForward then <start forward> else if startBackward then <start backward>
//          else if pre(mode) == Forward then <forward> else <backward>)
// MSL 4.0's rotational a_relfric ends with `else if pre(mode) == Backward then
// sa + tau0_max else sa - sign(w_relfric)*tau0_max`, the translational one with
// `else sa + f0_max`: the last branch is reached only when free or locked, so
// both are this equation. MSL's unit constants (unitTorque = 1, ...) are left out.
#include <optional>
#include <string>

#include "core/model/component.hpp"

namespace causeway::components::mechanics {

// The values of `mode` (MSL's constants).
inline constexpr double kModeUnknown = 3, kModeFree = 2, kModeForward = 1, kModeStuck = 0,
                        kModeBackward = -1;

// Names and units that differ between the rotational and translational variants.
struct FrictionDomain {
  std::string speed;              // "w_relfric"
  std::string speed_unit;         // "rad/s"
  std::string acceleration_unit;  // "rad/s2"
  std::string force;              // "tau0"
  std::string force_unit;         // "N.m"
  std::string small;              // "w_small"
  double small_default;           // MSL: 1e10 rad/s (rotational), 1e-3 m/s (translational)
  std::string small_description;
  std::string force_word;  // "torque" or "force", for descriptions

  static FrictionDomain rotational();
  static FrictionDomain translational();
};

class FrictionModes {
 public:
  // Declares PartialFriction's parameter and variables in `owner`.
  FrictionModes(model::Component& owner, const FrictionDomain& domain);

  // PartialFriction's five equations. With stops (MassWithStopAndFriction),
  // allow_forward / allow_backward guard the start of sliding and the mode.
  void equations(model::Equations& eq, const std::optional<model::Expr>& allow_forward = {},
                 const std::optional<model::Expr>& allow_backward = {}) const;

  // The friction torque (force) of the owner: sa while locked, 0 while free,
  // else the sliding characteristic of the current direction.
  model::Expr friction(const model::Expr& start_forward, const model::Expr& start_backward,
                       const model::Expr& forward, const model::Expr& backward) const;

  model::Expr w_small, w_relfric, a_relfric, tau0, tau0_max, free;
  model::Expr sa, startForward, startBackward, locked, mode;
};

}  // namespace causeway::components::mechanics
