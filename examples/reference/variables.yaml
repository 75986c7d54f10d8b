# Variables (docs/netlist-reference.md, "variables").
#
# Shows: model-level unknowns with their attributes: start (a number, a
# quantity or an expression over parameters), fixed (start is an initial
# condition, not just a guess), unit, nominal, stateSelect and description.
# A variable that appears without der() is algebraic; its start value is only
# a guess for the initial Newton iteration.
#
# A mass m on a spring k with damping d, released from x0 = 10 cm at rest:
#   der(x) = v,  m*der(v) = -k*x - d*v,  and an algebraic energy E.
# Expected result (m = 1 kg, k = 100 N/m, d = 2 N.s/m; w0 = 10 rad/s,
# zeta = 0.1, wd = 9.9498744 rad/s):
#   x(t) = x0*exp(-t)*(cos(wd*t) + sin(wd*t)/wd)  [m]
#   E = m*v^2/2 + k*x^2/2 starts at 0.5 J and decays; x(1 s) = -0.033685 m.
model: Variables
description: Model-level unknowns and their attributes
parameters:
  m: {value: 1, unit: kg}
  k: {value: 100, unit: N/m}
  d: {value: 2, unit: N.s/m}
  x0: {value: 10 cm, unit: m}
variables:
  x: {start: x0, fixed: true, unit: m, stateSelect: prefer, description: position}
  v: {start: 0, fixed: true, unit: m/s, nominal: 1, description: velocity}
  E: {start: 1, unit: J, description: stored energy (algebraic; start is a guess)}
equations:
  - der(x) = v
  - m*der(v) = -k*x - d*v
  - E = m*v^2/2 + k*x^2/2
experiment: {startTime: 0, stopTime: 5, interval: 10 ms, tolerance: 1e-8}
outputs: [x, v, E]
