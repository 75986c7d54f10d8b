# A mass at rest on a floor; at t = 0.5 s a 15 N push (above the static
# friction f0_max = 1.001*F_Coulomb = 5.005 N) sets it sliding. With
# F_Stribeck = 0: m*a = F - F_Coulomb - F_prop*v, so from t0 = 0.5 s
#   v(t) = v_inf*(1 - exp(-(t - t0)/T)),  v_inf = (F - F_Coulomb)/F_prop = 5 m/s,
#   T = m/F_prop = 1 s;  s(t) = v_inf*((t - t0) - T*(1 - exp(-(t - t0)/T))).
model: FrictionBreakaway
uses: [Mechanics.Translational.Components, Mechanics.Translational.Sources, Blocks.Sources]
components:
  step: {type: Step, height: 15, startTime: 0.5}
  push: {type: Force}
  mass: {type: MassWithStopAndFriction, m: 2, F_Coulomb: 5, F_Stribeck: 0, F_prop: 2, fexp: 2}
connections:
  - [step.y, push.f]
  - [push.flange, mass.flange_a]
initial:
  - mass.s = 0
  - mass.v = 0
experiment: {startTime: 0, stopTime: 3, interval: 10 ms, tolerance: 1e-8}
outputs: [mass.s, mass.v, mass.a, mass.f, mass.mode]
