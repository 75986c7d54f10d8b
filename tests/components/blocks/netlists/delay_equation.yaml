# The delay differential equation x' = -x(t - 1), x = 1 up to t = 0, solved by
# the method of steps: x = 1 - t on [0, 1], x = 2 - 2t + (t^2 - 1)/2 on [1, 2],
# x(3) = -1/6. delay() holds x(t0) before t0 + 1, as Modelica defines it.
model: DelayEquation
variables:
  x: {}
equations:
  - der(x) = -delay(x, 1)
initial:
  - x = 1
experiment: {stopTime: 3, interval: 0.25, tolerance: 1e-10}
