# A 20 N push drives a mass (L = 0.2 m, m = 1 kg, F_Coulomb = 5 N) into the
# stop smax = 1 m: a = 15 m/s2, the right end reaches smax when s = 0.9 m, at
# t1 = sqrt(2*0.9/15) = 0.34641 s with v = 5.1962 m/s; the impact is inelastic
# (v := 0) and the push keeps the mass at the stop: stuck, with the friction
# force f = sa = 20 N taking the push. At t = 1 s the push turns to -20 N: the
# mass leaves the stop backward with a = (-20 + 5)/1 = -15 m/s2.
model: FrictionPushStop
uses: [Mechanics.Translational.Components, Mechanics.Translational.Sources, Blocks.Sources]
components:
  step: {type: Step, offset: 20, height: -40, startTime: 1}
  push: {type: Force}
  mass: {type: MassWithStopAndFriction, L: 0.2, smax: 1, smin: -5, m: 1, F_Coulomb: 5,
         F_Stribeck: 0, F_prop: 0}
connections:
  - [step.y, push.f]
  - [push.flange, mass.flange_a]
initial:
  - mass.s = 0
  - mass.v = 0
experiment: {startTime: 0, stopTime: 1.5, interval: 1 ms, tolerance: 1e-8}
outputs: [mass.s, mass.v, mass.a, mass.f, mass.mode, mass.stopped]
