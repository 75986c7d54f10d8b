# A sliding mass stopped by Mechanics.Translational.Components.Brake, the
# translational mirror of Rotational.Components.Brake (stick/slip by state
# events): free (mode 2) while f_normalized = 0, sliding forward (mode 1)
# against cgeo*fn_max*mu_pos(0) once it closes, stuck (mode 0) when v reaches 0.
#
# Expected (checked by tests/components/mechanics/clutch_test.cpp):
# A mass (m = 2 kg) moving at v0 = 3 m/s; at t = 0.5 s (s = 1.5 m) a brake
# closes (mu = 0.4, cgeo = 1, fn_max = 15 N: 6 N against the motion), so it
# decelerates at 3 m/s2, stops at t = 0.5 + m*v0/6 = 1.5 s at s = 3 m and stays.
# The brake's support (useSupport) on a Fixed takes the reaction force.
# --set v0=-3 mirrors it.
model: TranslationalBrakeStop
description: A sliding mass stopped by a translational brake
uses: [Mechanics.Translational.Components, Blocks.Sources]
parameters:
  v0: {value: 3, unit: m/s, description: initial velocity}
components:
  mass: {type: Mass, m: 2, s: {fixed: true, start: 0}, v: {fixed: true, start: v0}}
  brake: {type: Brake, mu_pos: [[0, 0.4]], cgeo: 1, fn_max: 15, peak: 1.2, useSupport: true}
  fixed: {type: Fixed}
  command: {type: Step, startTime: 0.5}
connections:
  - [mass.flange_b, brake.flange_a]
  - [brake.support, fixed.flange]
  - [command.y, brake.f_normalized]
experiment: {startTime: 0, stopTime: 2.5, interval: 10 ms, tolerance: 1e-8}
outputs: [mass.s, mass.v, brake.f, brake.mode, brake.free, brake.locked, brake.mu, brake.fn,
          brake.support.f]
