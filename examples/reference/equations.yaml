# Equations (docs/netlist-reference.md, "equations").
#
# Shows: equations are strings in Modelica syntax, with `=` between two
# expressions (either side may hold the unknowns); der(), time, built-in
# functions, if-then-else expressions wrapped in noEvent (no event is
# generated), and an implicit nonlinear equation solved by Newton's method.
#
# Expected result:
#   u = sin(2*pi*f*time)            a sine input, f = 1 Hz
#   r = max(u, 0) = noEvent(if u > 0 then u else 0)   half-wave rectified
#   y^3 + y = 2*r + 8*r^3           implicit in y: its only real root is y = 2*r
#   der(q) = r, q(0) = 0            q(1) = 1/pi = 0.31830989 (one positive half-wave)
model: Equations
description: Equations in Modelica syntax
parameters:
  f: 1 Hz
  pi: 3.141592653589793
variables:
  u: {}
  r: {}
  y: {start: 0}
  q: {start: 0, fixed: true}
equations:
  - u = sin(2*pi*f*time)
  - r = noEvent(if u > 0 then u else 0)
  - y^3 + y = 2*r + 8*r^3
  - der(q) = r
experiment: {startTime: 0, stopTime: 1, interval: 10 ms, tolerance: 1e-8}
outputs: [u, r, y, q]
