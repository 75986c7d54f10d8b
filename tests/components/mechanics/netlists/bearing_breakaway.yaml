# A torque ramp tau = 1 N.m/s * t on an inertia (J = 0.5 kg.m2) in a bearing
# with tau_pos = [[0, 2], [4, 3]] (2 N.m + 0.25 N.m.s/rad*w), peak = 1.5:
# stuck until the torque reaches peak*tau_pos(0) = 3 N.m at t = 3 s, then
# sliding against tau_pos(w) = 2 + 0.25*w:
#   J*der(w) = t - 2 - 0.25*w,  w(3) = 0.
model: BearingBreakaway
uses: [Mechanics.Rotational.Components, Mechanics.Rotational.Sources, Blocks.Sources]
components:
  ramp: {type: Ramp, height: 10, duration: 10}
  drive: {type: Torque}
  inertia: {type: Inertia, J: 0.5}
  bearing: {type: BearingFriction, tau_pos: [[0, 2], [4, 3]], peak: 1.5}
connections:
  - [ramp.y, drive.tau]
  - [drive.flange, inertia.flange_a]
  - [inertia.flange_b, bearing.flange_a]
initial:
  - inertia.phi = 0
  - inertia.w = 0
experiment: {startTime: 0, stopTime: 6, interval: 10 ms, tolerance: 1e-8}
outputs: [inertia.phi, inertia.w, bearing.tau, bearing.mode, bearing.locked, drive.tau]
