# A step into a first-order lag: Blocks.Sources.Step drives
# Blocks.Continuous.FirstOrder (k/(T*s + 1)).
#
# Shows: a signal source feeding a continuous block whose output is its state,
# starting from y_start.
#
# Expected result (height 1 at t0 = 0.5 s, k = 2, T = 0.2 s, y(0) = y_start = 0):
#   f.y = 0                                 for t < t0
#   f.y = k*(1 - exp(-(t - t0)/T))          for t >= t0
# e.g. f.y(0.7) = 2*(1 - exp(-1)) = 1.2642411, f.y(1.5) = 2*(1 - exp(-5)) = 1.9865241,
# tending to k*height = 2.
model: FirstOrderStep
description: Step response of a first-order block
uses: [Blocks.Sources, Blocks.Continuous]
components:
  step: {type: Step, height: 1, startTime: 0.5}
  f: {type: FirstOrder, k: 2, T: 0.2, y_start: 0}
connections:
  - [step.y, f.u]
experiment: {startTime: 0, stopTime: 2, interval: 10 ms, tolerance: 1e-8}
outputs: [step.y, f.y]
