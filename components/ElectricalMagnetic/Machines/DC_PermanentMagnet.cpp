#include "components/ElectricalMagnetic/Machines/DC_PermanentMagnet.hpp"

#include <numbers>

#include "core/model/registry.hpp"

namespace causeway::components::machines {
namespace {

// MSL Machines.Thermal.convertAlpha: alpha at T_ref from alpha at 20 degC.
model::Expr alpha_at(const model::Expr& alpha20, const model::Expr& T_ref) {
  return alpha20 / (1.0 + alpha20 * (T_ref - 293.15));
}

// MSL Machines.Thermal.convertResistance: R given at T_ref, evaluated at T.
model::Expr resistance_at(const model::Expr& R, const model::Expr& T_ref,
                          const model::Expr& alpha20, const model::Expr& T) {
  return R * (1.0 + alpha_at(alpha20, T_ref) * (T - T_ref));
}

}  // namespace

DC_PermanentMagnet::DC_PermanentMagnet()
    : p(connector<domains::electrical::PositivePin>("p")),
      n(connector<domains::electrical::NegativePin>("n")),
      flange(connector<domains::rotational::Flange_a>("flange")) {
  VaNominal = parameter("VaNominal", "V", 100.0, "Nominal armature voltage");
  IaNominal =
      parameter("IaNominal", "A", 100.0, "Nominal armature current (>0..Motor, <0..Generator)");
  wNominal =
      parameter("wNominal", "rad/s", 1425.0 * 2.0 * std::numbers::pi / 60.0, "Nominal speed");
  TaNominal = parameter("TaNominal", "K", 293.15, "Nominal armature temperature");
  Ra = parameter("Ra", "Ohm", 0.05, "Armature resistance at TaRef");
  TaRef = parameter("TaRef", "K", 293.15, "Reference temperature of armature resistance");
  alpha20a = parameter("alpha20a", "1/K", 0.0, "Temperature coefficient of armature resistance");
  La = parameter("La", "H", 0.0015, "Armature inductance");
  Jr = parameter("Jr", "kg.m2", 0.15, "Rotor's moment of inertia");
  TaOperational = parameter("TaOperational", "K", 293.15, "Operational armature temperature");
  ViNominal = add_parameter("ViNominal", "V",
                            VaNominal - resistance_at(Ra, TaRef, alpha20a, TaNominal) * IaNominal,
                            "Nominal induced voltage")
                  .expr();
  k = add_parameter("k", "N.m/A", ViNominal / wNominal,
                    "Torque and voltage constant (= ViNominal/wNominal)")
          .expr();

  va = variable("va", "V", {.description = "Armature voltage"});
  ia = variable("ia", "A", {.start = 0.0, .description = "Armature current"});
  vai = variable("vai", "V", {.description = "Induced armature voltage (= k*wMechanical)"});
  tauElectrical = variable("tauElectrical", "N.m", {.description = "Electromagnetic torque"});
  phiMechanical =
      variable("phiMechanical", "rad",
               {.start = 0.0, .description = "Mechanical angle of rotor against stator"});
  wMechanical = variable(
      "wMechanical", "rad/s",
      {.start = 0.0, .description = "Mechanical angular velocity of rotor against stator"});
  tauShaft = variable("tauShaft", "N.m", {.description = "Shaft torque"});
}

void DC_PermanentMagnet::equations(model::Equations& eq) const {
  eq.add(va == p.v - n.v);
  eq.add(ia == p.i);
  eq.add(0.0 == p.i + n.i);
  eq.add(va == resistance_at(Ra, TaRef, alpha20a, TaOperational) * ia + La * der(ia) + vai);
  eq.add(vai == k * wMechanical);
  eq.add(tauElectrical == k * ia);
  eq.add(phiMechanical == flange.phi);
  eq.add(wMechanical == der(phiMechanical));
  eq.add(Jr * der(wMechanical) == tauElectrical + flange.tau);
  eq.add(tauShaft == -flange.tau);
}

CAUSEWAY_COMPONENT(DC_PermanentMagnet, "ElectricalMagnetic.Machines.DC_PermanentMagnet",
                   "Permanent magnet DC machine: armature Ra, La and induced voltage k*w; "
                   "rotor inertia Jr");

}  // namespace causeway::components::machines
