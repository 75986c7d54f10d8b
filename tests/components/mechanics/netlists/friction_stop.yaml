# A mass (L = 0.2 m, m = 1 kg, F_Coulomb = 1 N) slides at v0 = 3 m/s towards
# the stop smax = 1 m: it decelerates at 1 m/s2, its right end reaches smax
# when s = 0.9 m, at t1 = 3 - sqrt(9 - 1.8) = 0.316718 s with
# v = sqrt(7.2) = 2.683282 m/s; the impact is inelastic (v := 0) and the mass
# rests at the stop. At t = 1 s a -10 N pull (beyond the static friction
# 1.001 N) takes it off the stop backward with a = (-10 + 1)/1 = -9 m/s2.
model: FrictionStop
uses: [Mechanics.Translational.Components, Mechanics.Translational.Sources, Blocks.Sources]
components:
  pull: {type: Step, height: -10, startTime: 1}
  force: {type: Force}
  mass: {type: MassWithStopAndFriction, L: 0.2, smax: 1, smin: -5, m: 1, F_Coulomb: 1,
         F_Stribeck: 0, F_prop: 0, v: {start: 3, fixed: true}}
connections:
  - [pull.y, force.f]
  - [force.flange, mass.flange_a]
initial:
  - mass.s = 0
experiment: {startTime: 0, stopTime: 1.5, interval: 1 ms, tolerance: 1e-8}
outputs: [mass.s, mass.v, mass.a, mass.f, mass.mode, mass.stopped]
