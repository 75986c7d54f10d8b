# A mass (m = 1 kg, at rest) on a SupportFriction with the linear sliding
# characteristic f_pos = [[0, 5], [1, 7]] (f = 5 + 2*v) and peak = 1.5
# (static friction 7.5 N), pushed by 10*t N: stuck until t = 0.75 s, then
# m*der(v) = 10*t - 5 - 2*v, i.e. v = 5*t - 5 + 1.25*exp(-2*(t - 0.75)).
model: SupportFrictionBreakaway
uses: [Mechanics.Translational.Components, Mechanics.Translational.Sources, Blocks.Sources]
components:
  push: {type: Ramp, height: 20, duration: 2}
  force: {type: Force}
  mass: {type: Mass, m: 1, s: {fixed: true, start: 0}, v: {fixed: true, start: 0}}
  friction: {type: SupportFriction, f_pos: [[0, 5], [1, 7]], peak: 1.5}
connections:
  - [push.y, force.f]
  - [force.flange, mass.flange_a]
  - [mass.flange_b, friction.flange_a]
experiment: {startTime: 0, stopTime: 2, interval: 10 ms, tolerance: 1e-8}
outputs: [mass.s, mass.v, friction.f, friction.mode, friction.locked, friction.s_a, friction.s_b]
