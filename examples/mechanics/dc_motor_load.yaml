# A permanent magnet DC machine on a constant 100 V supply accelerates a load
# inertia against a constant load torque, from standstill to its steady state.
#
# Shows: ElectricalMagnetic.Machines.DC_PermanentMagnet coupling the electrical
# and rotational domains; its constant k follows from the nominal values as
# in MSL: k = (VaNominal - Ra*IaNominal)/wNominal.
#
# Expected result. Machine defaults (MSL): VaNominal = 100 V, IaNominal = 100 A,
# wNominal = 1425 rpm = 149.22565 rad/s, Ra = 0.05 Ohm, La = 1.5 mH, Jr = 0.15 kg.m2,
# so k = 95/149.22565 = 0.63661977 N.m/A (= 2/pi). With V = 100 V and a load of
# tau_load = 50 N.m, at steady state (der(ia) = 0, der(w) = 0):
#   ia = tau_load/k = 78.539816 A
#   w  = (V - Ra*ia)/k = 150.91113 rad/s
# reached after a few time constants (mechanical J*Ra/k^2 = 37 ms, electrical
# La/Ra = 30 ms); at 2 s the speed and current equal these to 1e-6.
model: DCMotorLoad
description: DC machine from a constant voltage driving an inertia against a load torque
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources,
       ElectricalMagnetic.Machines, Mechanics.Rotational.Components, Mechanics.Rotational.Sources]
parameters:
  V0: {value: 100 V, description: supply voltage}
  tau_load: {value: 50 N.m, description: load torque}
  J_load: {value: 0.15 kg.m2, description: load inertia}
components:
  source: {type: ConstantVoltage, V: V0}
  ground: {type: Ground}
  dcpm: {type: DC_PermanentMagnet}
  load: {type: Inertia, J: J_load}
  loadTorque: {type: ConstantTorque, tau_constant: "-tau_load"}
connections:
  - [source.p, dcpm.p]
  - [source.n, dcpm.n, ground.p]
  - [dcpm.flange, load.flange_a]
  - [load.flange_b, loadTorque.flange]
initial:
  - dcpm.ia = 0
  - dcpm.wMechanical = 0
  - dcpm.phiMechanical = 0
experiment: {startTime: 0, stopTime: 2, interval: 1 ms, tolerance: 1e-8}
outputs: [dcpm.ia, dcpm.wMechanical, dcpm.tauElectrical, dcpm.tauShaft, load.w]
