# Two inertias of 1 kg.m2 at rest, joined by a closed clutch (tau0 =
# mu*cgeo*fn_max = 4 N.m, peak = 1.2: breakaway at tau0_max = 4.8 N.m); a
# ramp torque 10*t N.m drives J1. Locked, both accelerate at 5*t rad/s2 and
# the clutch carries half the drive, 5*t N.m: it breaks loose at t = 0.96 s
# (w = 2.5*0.96^2 = 2.304 rad/s). Then it slides backward (w_rel = w2 - w1 < 0)
# with 4 N.m: der(w2) = 4, der(w1) = 10*t - 4.
model: ClutchBreakaway
uses: [Mechanics.Rotational.Components, Mechanics.Rotational.Sources, Blocks.Sources]
components:
  drive: {type: Ramp, height: 20, duration: 2}
  torque: {type: Torque}
  J1: {type: Inertia, J: 1, phi: {fixed: true, start: 0}, w: {fixed: true, start: 0}}
  clutch: {type: Clutch, mu_pos: [[0, 0.4]], cgeo: 0.1, fn_max: 100, peak: 1.2}
  J2: {type: Inertia, J: 1, phi: {fixed: true, start: 0}, w: {fixed: true, start: 0}}
  command: {type: Constant, k: 1}
connections:
  - [drive.y, torque.tau]
  - [torque.flange, J1.flange_a]
  - [J1.flange_b, clutch.flange_a]
  - [clutch.flange_b, J2.flange_a]
  - [command.y, clutch.f_normalized]
experiment: {startTime: 0, stopTime: 2, interval: 10 ms, tolerance: 1e-8}
outputs: [J1.w, J2.w, clutch.tau, clutch.mode, clutch.locked, clutch.w_rel]
