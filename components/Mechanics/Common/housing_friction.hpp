#pragma once
// What the friction elements between two rigidly joined flanges and their
// housing share, rotational (Rotational.Components.BearingFriction, Brake)
// and translational (Translational.Components.SupportFriction, Brake): MSL
// 4.0's PartialElementaryTwoFlangesAndSupport2 with PartialFriction's
// stick/slip (friction_modes.hpp), the loss going to the optional heat port.
// Rotational names; translational in brackets:
//   parameters  w_small [v_small] (FrictionModes); useSupport (ConditionalSupport);
//               useHeatPort (ConditionalHeatPort)
//   variables   translational only: s_a, s_b [m] distances of flange_a, flange_b from
//               the support (PartialElementaryTwoFlangesAndSupport2)
//   kinematics: phi = flange_a.phi - phi_support;  flange_b.phi = flange_a.phi;
//               w = der(phi);  a = der(w);  w_relfric = w;  a_relfric = a;
//               flange_a.tau + flange_b.tau - tau = 0
//               [s_a = flange_a.s - s_support;  s_b = flange_b.s - s_support]
//   losses:     tau = <friction torque (FrictionModes::friction)>;  lossPower = tau*w_relfric;
//               support.tau = -flange_a.tau - flange_b.tau;  heatPort.Q_flow = -lossPower;
//               PartialFriction's equations
// The owner declares phi, w, a, tau (s, v, a, f) and lossPower with its own
// descriptions and states tau0, tau0_max and free between the two groups.
// MSL's translational Brake writes its kinematics as s = s_a, s = s_b: the
// same equations, given here in SupportFriction's form.
#include <type_traits>

#include "components/Mechanics/Common/conditional_support.hpp"
#include "components/Mechanics/Rotational/Components/friction_modes.hpp"
#include "components/Thermal/HeatTransfer/Interfaces/conditional_heat_port.hpp"
#include "domains/mechanics/rotational/Flange.hpp"
#include "domains/mechanics/translational/Flange.hpp"

namespace causeway::components::mechanics {

struct RotationalHousing {
  using Flange = domains::rotational::Flange;
  using Support = RotationalSupport;
  static FrictionDomain friction_domain() { return FrictionDomain::rotational(); }
  static model::Expr position(const Flange& flange) { return flange.phi; }
  static model::Expr force(const Flange& flange) { return flange.tau; }
  static constexpr bool flange_distances = false;
};

struct TranslationalHousing {
  using Flange = domains::translational::Flange;
  using Support = TranslationalSupport;
  static FrictionDomain friction_domain() { return FrictionDomain::translational(); }
  static model::Expr position(const Flange& flange) { return flange.s; }
  static model::Expr force(const Flange& flange) { return flange.f; }
  static constexpr bool flange_distances = true;  // s_a, s_b
};

template <class Housing>
class HousingFriction {
 public:
  using Flange = typename Housing::Flange;

  // `flange_a` and `flange_b` are the owner's.
  HousingFriction(model::Component& owner, const Flange& flange_a, const Flange& flange_b)
      : flange_a_(flange_a),
        flange_b_(flange_b),
        modes_(owner, Housing::friction_domain()),
        support_(owner),
        heat_port_(owner) {
    if constexpr (Housing::flange_distances) {
      s_a_ =
          owner
              .add_variable("s_a", "m", {.description = "Distance between left flange and support"})
              .expr();
      s_b_ = owner
                 .add_variable("s_b", "m",
                               {.description = "Distance between right flange and support"})
                 .expr();
    }
  }

  void configure(const model::ParameterEvaluator& value) {
    support_.configure(value);
    heat_port_.configure(value);
  }
  const FrictionModes& modes() const { return modes_; }

  void kinematics(model::Equations& eq, const model::Expr& position, const model::Expr& speed,
                  const model::Expr& acceleration, const model::Expr& force) const {
    const model::Expr a_position = Housing::position(flange_a_);
    eq.add(position == a_position - support_.position());
    eq.add(Housing::position(flange_b_) == a_position);
    eq.add(speed == der(position));
    eq.add(acceleration == der(speed));
    eq.add(modes_.w_relfric == speed);
    eq.add(modes_.a_relfric == acceleration);
    eq.add(Housing::force(flange_a_) + Housing::force(flange_b_) - force == 0.0);
    if constexpr (Housing::flange_distances) {
      eq.add(s_a_ == a_position - support_.position());
      eq.add(s_b_ == Housing::position(flange_b_) - support_.position());
    }
  }

  // `forward` and `backward` are the sliding torques (forces) for w > 0 and
  // w < 0; starting to slide, the one of that direction.
  void losses(model::Equations& eq, const model::Expr& force, const model::Expr& lossPower,
              const model::Expr& forward, const model::Expr& backward) const {
    eq.add(force == modes_.friction(forward, backward, forward, backward));
    eq.add(lossPower == force * modes_.w_relfric);
    support_.equations(eq, -Housing::force(flange_a_) - Housing::force(flange_b_));
    heat_port_.equations(eq, lossPower);
    modes_.equations(eq);
  }

 private:
  const Flange& flange_a_;
  const Flange& flange_b_;
  FrictionModes modes_;
  typename Housing::Support support_;
  thermal::ConditionalHeatPort heat_port_;
  model::Expr s_a_, s_b_;
};

}  // namespace causeway::components::mechanics
