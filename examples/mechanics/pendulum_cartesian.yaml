# Planar pendulum in Cartesian coordinates: a point mass m on a massless rod of
# length L, written with model-level `variables` and `equations` only.
#
# Shows: a structural index-3 DAE. The constraint x^2 + y^2 = L^2 must be
# differentiated twice (Pantelides) and dummy derivatives chosen; F is the rod
# force (tension, F > 0 pulls the mass toward the pivot). Only two initial
# values are free: x and vx are fixed, y, vy and F follow from the constraint
# and its derivatives (their starts are guesses; y's picks the lower branch).
# x and vx are preferred as states: y is a poor state near the bottom (dy/dx = 0).
#
# Expected result (theta0 = 30 deg, g = 9.81 m/s2, L = 1 m):
#   period T = 4*sqrt(L/g)*K(sin(theta0/2)) = 2.0409899 s, where K is the
#   complete elliptic integral of the first kind, K(0.25881905) = 1.5981420
#   (the small-angle period 2*pi*sqrt(L/g) = 2.0060667 s is 1.7 % shorter);
#   x(0) = 0.5, y(0) = -0.8660254, F(0) = m*g*cos(theta0) = 8.4957092 N;
#   x = 0 at t = T/4, 3T/4, ...; x = -0.5 at T/2; x = 0.5 again at T, 2T, ...;
#   x^2 + y^2 = 1 and the energy m*(vx^2 + vy^2)/2 + m*g*y = -8.4957092 J hold
#   throughout (up to the tolerance).
model: PendulumCartesian
description: Cartesian pendulum, an index-3 DAE
parameters:
  m: {value: 1, unit: kg, description: mass of the bob}
  L: {value: 1, unit: m, description: rod length}
  g: {value: 9.81, unit: m/s2, description: gravity}
  theta0: {value: 30 deg, unit: rad, description: initial angle from the downward vertical}
variables:
  x: {start: "L*sin(theta0)", fixed: true, unit: m, stateSelect: prefer}
  y: {start: "-L*cos(theta0)", unit: m}
  vx: {start: 0, fixed: true, unit: m/s, stateSelect: prefer}
  vy: {start: 0, unit: m/s}
  F: {start: "m*g*cos(theta0)", unit: N}
equations:
  - der(x) = vx
  - der(y) = vy
  - m*der(vx) = -x*F/L
  - m*der(vy) = -y*F/L - m*g
  - x^2 + y^2 = L^2
experiment: {startTime: 0, stopTime: 10, interval: 1 ms, tolerance: 1e-8}
outputs: [x, y, vx, vy, F]
