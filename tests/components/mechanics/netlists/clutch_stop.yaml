# An inertia (J = 2 kg.m2) spinning at w0 = 10 rad/s against a closed clutch
# (f_normalized = 1; mu = 0.4, cgeo = 0.1, fn_max = 100 N) whose other
# flange is fixed: a sliding torque mu*cgeo*fn_max = 4 N.m, so it stops at
# t = J*w0/(mu*cgeo*fn_max) = 5 s after phi = J*w0^2/(2*4) = 25 rad and stays locked.
# --set w0=-10 mirrors it (forward sliding of the clutch: w_rel = -w > 0).
model: ClutchStop
uses: [Mechanics.Rotational.Components, Blocks.Sources]
parameters:
  w0: {value: 10, unit: rad/s, description: initial speed}
  J: {value: 2, unit: kg.m2, description: moment of inertia}
components:
  inertia: {type: Inertia, J: J, phi: {fixed: true, start: 0}, w: {fixed: true, start: w0}}
  clutch: {type: Clutch, mu_pos: [[0, 0.4]], cgeo: 0.1, fn_max: 100, peak: 1.2}
  fixed: {type: Fixed}
  command: {type: Constant, k: 1}
connections:
  - [inertia.flange_b, clutch.flange_a]
  - [clutch.flange_b, fixed.flange]
  - [command.y, clutch.f_normalized]
experiment: {startTime: 0, stopTime: 7, interval: 10 ms, tolerance: 1e-8}
outputs: [inertia.phi, inertia.w, clutch.tau, clutch.mode, clutch.free, clutch.locked,
          clutch.w_rel, clutch.mu, clutch.lossPower]
