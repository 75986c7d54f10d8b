#pragma once
// ElectricalMagnetic.Machines.DC_PermanentMagnet: permanent magnet DC machine
// (MSL 4.0 Machines.BasicMachines.DCMachines.DC_PermanentMagnet, with fixed
// stator (useSupport = false), fixed temperatures (useThermalPort = false) and
// no friction, core, stray load or brush losses, which are all zero by default
// in MSL). The armature is a resistor and an inductor in series with the
// induced voltage; the rotor is an inertia on the shaft.
//   connectors  p, n (Pin: MSL's pin_ap, pin_an); flange (Rotational Flange_a, the shaft)
//   parameters  VaNominal     [V]      = 100              nominal armature voltage
//               IaNominal     [A]      = 100              nominal armature current
//               wNominal      [rad/s]  = 1425 rpm         nominal speed
//               TaNominal     [K]      = 293.15           nominal armature temperature
//               Ra            [Ohm]    = 0.05             armature resistance at TaRef
//               TaRef         [K]      = 293.15           reference temperature of Ra
//               alpha20a      [1/K]    = 0                temperature coefficient of Ra (at 20
//               degC) La            [H]      = 0.0015           armature inductance Jr [kg.m2]  =
//               0.15             rotor's moment of inertia TaOperational [K]      = 293.15
//               operational armature temperature ViNominal     [V]      = VaNominal -
//               Ra(TaNominal)*IaNominal   nominal induced voltage k             [N.m/A]  =
//               ViNominal/wNominal   (MSL turnsRatio*psi_eNominal)
//   variables   va [V] = p.v - n.v; ia [A] (start 0) = p.i; vai [V]; tauElectrical [N.m];
//               phiMechanical [rad] (start 0); wMechanical [rad/s] (start 0); tauShaft [N.m]
//   equations   va = p.v - n.v;  ia = p.i;  0 = p.i + n.i
//               va = Ra(TaOperational)*ia + La*der(ia) + vai
//               vai = k*wMechanical;  tauElectrical = k*ia
//               phiMechanical = flange.phi;  wMechanical = der(phiMechanical)
//               Jr*der(wMechanical) = tauElectrical + flange.tau;  tauShaft = -flange.tau
//   with Ra(T) = Ra*(1 + alpha*(T - TaRef)), alpha = alpha20a/(1 + alpha20a*(TaRef - 293.15))
//   (MSL Machines.Thermal.convertResistance and convertAlpha).
// Steady state at armature voltage V and shaft load tau_load:
//   ia = tau_load/k,  wMechanical = (V - Ra*ia)/k.
#include "core/model/component.hpp"
#include "domains/electrical/Pin.hpp"
#include "domains/mechanics/rotational/Flange.hpp"

namespace causeway::components::machines {

class DC_PermanentMagnet : public model::Component {
 public:
  DC_PermanentMagnet();
  void equations(model::Equations& eq) const override;

 private:
  domains::electrical::PositivePin& p;
  domains::electrical::NegativePin& n;
  domains::rotational::Flange_a& flange;
  model::Expr VaNominal, IaNominal, wNominal, TaNominal, Ra, TaRef, alpha20a, La, Jr, TaOperational,
      ViNominal, k;
  model::Expr va, ia, vai, tauElectrical, phiMechanical, wMechanical, tauShaft;
};

}  // namespace causeway::components::machines
