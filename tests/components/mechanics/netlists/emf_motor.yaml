# The DC motor of examples/mechanics/dc_motor_load.yaml assembled from its
# parts: Resistor, Inductor and RotationalEMF (k = 2/pi N.m/A) driving the
# rotor and load inertias (0.15 + 0.15 kg.m2) against 50 N.m.
# Steady state: i = 50/k = 78.539816 A, w = (100 - 0.05*i)/k = 150.91113 rad/s.
model: EmfMotor
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources,
       Mechanics.Rotational.Components, Mechanics.Rotational.Sources]
components:
  source: {type: ConstantVoltage, V: 100}
  ground: {type: Ground}
  ra: {type: Resistor, R: 0.05}
  la: {type: Inductor, L: 0.0015}
  emf: {type: RotationalEMF, k: "2/3.141592653589793"}
  rotor: {type: Inertia, J: 0.3}
  loadTorque: {type: ConstantTorque, tau_constant: -50}
connections:
  - [source.p, ra.p]
  - [ra.n, la.p]
  - [la.n, emf.p]
  - [emf.n, source.n, ground.p]
  - [emf.flange, rotor.flange_a]
  - [rotor.flange_b, loadTorque.flange]
initial:
  - la.i = 0
  - rotor.w = 0
  - rotor.phi = 0
experiment: {startTime: 0, stopTime: 2, interval: 1 ms, tolerance: 1e-8}
outputs: [la.i, rotor.w, emf.v, emf.flange.tau]
