# Two inertias, J1 = 2 kg.m2 at w0 = 10 rad/s and J2 = 3 kg.m2 at rest,
# joined by a clutch that closes at t = 0.5 s (mu = 0.4, cgeo = 0.1 m,
# fn_max = 100 N: a sliding torque of 4 N.m). Open, nothing is transmitted;
# sliding, w1 = 10 - 2*(t - 0.5) and w2 = (4/3)*(t - 0.5); they meet at
# t = 3.5 s at w = J1*w0/(J1 + J2) = 4 rad/s (angular momentum 20 N.m.s
# kept) and turn together from then on. The heat port takes the loss:
# J1*w0^2/2 - (J1 + J2)*4^2/2 = 60 J, into a 1 J/K capacitor from 300 K: 360 K.
model: ClutchCouple
uses: [Mechanics.Rotational.Components, Blocks.Sources, Thermal.HeatTransfer.Components]
components:
  J1: {type: Inertia, J: 2, phi: {fixed: true, start: 0}, w: {fixed: true, start: 10}}
  clutch: {type: Clutch, mu_pos: [[0, 0.4]], cgeo: 0.1, fn_max: 100, peak: 1.2, useHeatPort: true}
  J2: {type: Inertia, J: 3, phi: {fixed: true, start: 0}, w: {fixed: true, start: 0}}
  command: {type: Step, startTime: 0.5}
  heat: {type: HeatCapacitor, C: 1, T: {fixed: true, start: 300}}
connections:
  - [J1.flange_b, clutch.flange_a]
  - [clutch.flange_b, J2.flange_a]
  - [command.y, clutch.f_normalized]
  - [clutch.heatPort, heat.port]
experiment: {startTime: 0, stopTime: 5, interval: 10 ms, tolerance: 1e-8}
outputs: [J1.w, J2.w, clutch.tau, clutch.mode, clutch.locked, clutch.w_rel, clutch.lossPower,
          heat.T]
