# A one-way clutch (Mechanics.Rotational.Components.OneWayClutch) as a
# freewheel, as in a bicycle hub: disengaged (f_normalized = 0), it passes
# torque only one way.
#
# Shows: the overrunning, locked and overrunning-again phases. J2 on
# flange_b coasts at 10 rad/s while the driver J1 on flange_a catches up.
#
# Expected (checked by tests/components/mechanics/clutch_test.cpp):
# J2 = 1 kg.m2 on flange_b coasts at 10 rad/s while J1 = 1 kg.m2 on flange_a
# is driven from rest by 2 N.m. w_rel = w2 - w1 = 10 - 2*t > 0: no torque, until the
# speeds meet at t = 5 s; then the freewheel locks and J1 drives both at
# 1 rad/s2 (clutch.tau = -J2*1 = -1 N.m). At t = 8 s (w = 13 rad/s) the drive
# turns to -2 N.m: J1 decelerates at 2 rad/s2 and J2 overruns freely at 13 rad/s.
model: OneWayClutchFreewheel
description: A disengaged one-way clutch as a freewheel
uses: [Mechanics.Rotational.Components, Mechanics.Rotational.Sources, Blocks.Sources]
components:
  drive: {type: Step, offset: 2, height: -4, startTime: 8}
  torque: {type: Torque}
  J1: {type: Inertia, J: 1, phi: {fixed: true, start: 0}, w: {fixed: true, start: 0}}
  clutch: {type: OneWayClutch, mu_pos: [[0, 0.4]], cgeo: 0.1, fn_max: 100}
  J2: {type: Inertia, J: 1, phi: {fixed: true, start: 0}, w: {fixed: true, start: 10}}
  command: {type: Constant, k: 0}
connections:
  - [drive.y, torque.tau]
  - [torque.flange, J1.flange_a]
  - [J1.flange_b, clutch.flange_a]
  - [clutch.flange_b, J2.flange_a]
  - [command.y, clutch.f_normalized]
experiment: {startTime: 0, stopTime: 10, interval: 10 ms, tolerance: 1e-8}
outputs: [J1.w, J2.w, clutch.tau, clutch.locked, clutch.stuck, clutch.startForward, clutch.free,
          clutch.w_rel, clutch.lossPower]
