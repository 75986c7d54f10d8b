# The initType of the Blocks.Continuous blocks (Modelica.Blocks.Types.Init),
# each block fed by the constant u = 2 from t = 0:
#   f     FirstOrder  k = 3, T = 0.5, SteadyState            y = k*u = 6 throughout
#   g     FirstOrder  k = 3, T = 0.5, InitialOutput, y_start = 1   y = 6 - 5*exp(-t/T)
#   s2    SecondOrder k = 2, w = 10, D = 0.3, SteadyState    y = 4, yd = 0 throughout
#   pi    PI          k = 2, T = 0.5, InitialOutput, y_start = 7   x(0) = 7/k - u = 1.5, x = 1.5 + u*t/T
#   pis   PI          k = 2, T = 0.5, InitialState, x_start = -1   x = -1 + u*t/T
#   d     Derivative  k = 1, T = 0.01, SteadyState           x = u = 2, y = 0 throughout
#   di    Derivative  k = 1, T = 0.1, InitialState, x_start = 1    y = k/T*(u - 1)*exp(-t/T)
#   pid   PID         InitialOutput, y_start = 3 (D steady: xd = u; y = k*(u + xi) gives xi(0) = 1)
#   lim   LimIntegrator k = 1, outMax = 10, NoInit, y_start = 5   y = 5 + u*t (a guess, kept)
#   integ Integrator  InitialOutput, y_start = -1             y = -1 + u*t
model: InitTypes
uses: [Blocks.Sources, Blocks.Continuous]
components:
  u: {type: Constant, k: 2}
  f: {type: FirstOrder, k: 3, T: 0.5, initType: SteadyState}
  g: {type: FirstOrder, k: 3, T: 0.5, initType: InitialOutput, y_start: 1}
  s2: {type: SecondOrder, k: 2, w: 10, D: 0.3, initType: SteadyState}
  pi: {type: PI, k: 2, T: 0.5, initType: InitialOutput, y_start: 7}
  pis: {type: PI, k: 2, T: 0.5, initType: InitialState, x_start: -1}
  d: {type: Derivative, initType: SteadyState}
  di: {type: Derivative, T: 0.1, initType: InitialState, x_start: 1}
  pid: {type: PID, initType: InitialOutput, y_start: 3}
  lim: {type: LimIntegrator, outMax: 10, initType: NoInit, y_start: 5}
  integ: {type: Integrator, initType: InitialOutput, y_start: -1}
connections:
  - [u.y, f.u, g.u, s2.u, pi.u, pis.u, d.u, di.u, pid.u, lim.u, integ.u]
experiment: {startTime: 0, stopTime: 1, interval: 10 ms, tolerance: 1e-9}
outputs: [f.y, g.y, s2.y, s2.yd, pi.x, pi.y, pis.x, d.x, d.y, di.y, pid.y, pid.xi, pid.xd, lim.y, integ.y]
