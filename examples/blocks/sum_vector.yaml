# Blocks.Math.Sum of three signals with the coefficient vector k, and
# Blocks.Math.MultiProduct of two: the input connectors u[1..nin] exist once
# the size parameter is known and are connected by index.
#
#   mix = Sum(nin = 3, k = {2, -1, 0.5}) of a sine, a ramp and a constant
#   power = MultiProduct(nu = 2) of the sine and itself
#
# Shows: a vector parameter written as a YAML list (`k: [2, -1, 0.5]`),
# connectors sized by an Integer parameter, an element addressed as `mix.u[2]`
# in a connection and `mix.k[1]` in an equation.
#
# Expected result (sine amplitude 1, f = 1 Hz; ramp 0 -> 3 over 0..1 s, then 3;
# constant 4):
#   mix.y   = 2*sin(2*pi*t) - 3*min(t, 1) + 0.5*4
#   power.y = sin(2*pi*t)^2
#   check   = mix.y - mix.k[1]*sine.y = 2 - 3*min(t, 1)
# e.g. mix.y(0.25) = 2 - 0.75 + 2 = 3.25, mix.y(2) = -1; power.y(0.25) = 1.
model: SumVector
description: Weighted sum of a signal vector and a product of signals
uses: [Blocks.Sources, Blocks.Math]
components:
  sine: {type: Sine, amplitude: 1, f: 1 Hz}
  ramp: {type: Ramp, height: 3, duration: 1}
  four: {type: Constant, k: 4}
  mix: {type: Sum, nin: 3, k: [2, -1, 0.5]}
  power: {type: MultiProduct, nu: 2}
connections:
  - [sine.y, mix.u[1], power.u[1], power.u[2]]
  - [ramp.y, mix.u[2]]
  - [four.y, mix.u[3]]
variables:
  check: {}
equations:
  - check = mix.y - mix.k[1]*sine.y
experiment: {startTime: 0, stopTime: 2, interval: 10 ms, tolerance: 1e-8}
outputs: [sine.y, ramp.y, mix.y, power.y, check]
