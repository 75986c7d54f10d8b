# A flywheel in a bearing with Coulomb and viscous friction
# (Mechanics.Rotational.Components.BearingFriction), driven by an
# alternating torque 2*sin(pi*t) N.m: it sticks and slips in both directions.
#
# Shows: MSL's friction table tau_pos = [w, tau] rows ([[0, 1], [1, 1.2]]:
# 1 N.m + 0.2 N.m.s/rad*|w|, extrapolated through its last two rows); static
# friction (peak*tau_pos(0) = 1.5 N.m) holding the flywheel while the drive
# torque is small, sliding against tau_pos(|w|) forward and backward, sticking again whenever the
# speed reaches zero while the torque is below 1.5 N.m.
#
# Expected: stuck (w = 0 exactly, bearing.tau = drive torque) until
# 2*sin(pi*t) = 1.5 at t = asin(0.75)/pi = 0.26995 s; forward sliding (mode 1)
# until w returns to 0 at t = 1.1829 s, while the torque is only -1.087 N.m:
# stuck again until it reaches -1.5 N.m at t = 1.26995 s; backward sliding
# (mode -1) until t = 2.1829 s; and so on with period 2 s. While sliding,
# J*der(w) = 2*sin(pi*t) - sign(w)*(1 + 0.2*|w|). A few events per second
# (besides the changes of mode, the relations on sa cross their thresholds).
model: BearingStickSlip
description: A flywheel in a bearing with friction under an alternating torque
uses: [Mechanics.Rotational.Components, Mechanics.Rotational.Sources, Blocks.Sources]
components:
  torque: {type: Sine, amplitude: 2, f: 0.5}
  drive: {type: Torque}
  flywheel: {type: Inertia, J: 1}
  bearing: {type: BearingFriction, tau_pos: [[0, 1], [1, 1.2]], peak: 1.5}
connections:
  - [torque.y, drive.tau]
  - [drive.flange, flywheel.flange_a]
  - [flywheel.flange_b, bearing.flange_a]
initial:
  - flywheel.phi = 0
  - flywheel.w = 0
experiment: {startTime: 0, stopTime: 6, interval: 10 ms, tolerance: 1e-8}
outputs: [flywheel.phi, flywheel.w, bearing.tau, bearing.mode, bearing.locked, torque.y]
