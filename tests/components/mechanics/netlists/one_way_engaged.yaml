# An engaged one-way clutch (f_normalized = 1; mu = 0.4, cgeo = 0.1 m,
# fn_max = 100 N: tau0 = 4 N.m, peak = 1.1: tau0_max = 4.4 N.m) between a
# fixed flange_a and J2 = 2 kg.m2 on flange_b at 10 rad/s: it slides forward
# (w_rel = w2 > 0) against 4 N.m and stops at t = J2*10/4 = 5 s. Stuck, a
# torque of -10 N.m on J2 from t = 6 s is held by the freewheel
# (clutch.tau = -10 N.m, no motion), +4.2 N.m from 6.5 s (above the sliding
# 4 N.m, below the static 4.4 N.m) by the clutch, and +6 N.m from t = 7 s
# breaks it loose forward: der(w2) = (6 - 4)/2 = 1 rad/s2.
model: OneWayEngaged
uses: [Mechanics.Rotational.Components, Mechanics.Rotational.Sources, Blocks.Sources]
components:
  fixed: {type: Fixed}
  clutch: {type: OneWayClutch, mu_pos: [[0, 0.4]], cgeo: 0.1, fn_max: 100, peak: 1.1}
  J2: {type: Inertia, J: 2, phi: {fixed: true, start: 0}, w: {fixed: true, start: 10}}
  load: {type: TimeTable, table: [[0, 0], [6, 0], [6, -10], [6.5, -10], [6.5, 4.2], [7, 4.2], [7, 6],
                               [9, 6]]}
  torque: {type: Torque}
  command: {type: Constant, k: 1}
connections:
  - [fixed.flange, clutch.flange_a]
  - [clutch.flange_b, J2.flange_a]
  - [load.y, torque.tau]
  - [torque.flange, J2.flange_b]
  - [command.y, clutch.f_normalized]
experiment: {startTime: 0, stopTime: 9, interval: 10 ms, tolerance: 1e-8}
outputs: [J2.w, J2.phi, clutch.tau, clutch.locked, clutch.stuck, clutch.startForward,
          clutch.w_rel, clutch.lossPower]
