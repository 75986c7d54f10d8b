# A mass on a floor (MassWithStopAndFriction) pushed by 10 N, below its
# static friction f0_max = 1.001*(F_Coulomb + F_Stribeck) = 15.015 N: it
# stays stuck, v = 0 exactly, and the friction force takes the push (f = 10 N).
model: FrictionStuck
uses: [Mechanics.Translational.Components, Mechanics.Translational.Sources]
components:
  push: {type: ConstantForce, f_constant: 10}
  mass: {type: MassWithStopAndFriction, m: 2, F_Coulomb: 5, F_Stribeck: 10, F_prop: 1, fexp: 2}
connections:
  - [push.flange, mass.flange_a]
initial:
  - mass.s = 0
  - mass.v = 0
experiment: {startTime: 0, stopTime: 2, interval: 10 ms, tolerance: 1e-8}
outputs: [mass.s, mass.v, mass.a, mass.f, mass.mode, mass.locked]
