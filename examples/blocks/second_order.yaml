# Step response of an underdamped second-order block
# (Blocks.Continuous.SecondOrder, k/((s/w)^2 + 2*D*(s/w) + 1)).
#
# Shows: a block with two states (y and yd), an oscillating response.
#
# Expected result (unit step at t = 0, k = 1, w = 10 rad/s, D = 0.2, at rest at t = 0):
#   wd = w*sqrt(1 - D^2) = 9.7979590 rad/s,  phi = acos(D)
#   s.y = k*(1 - exp(-D*w*t)*sin(wd*t + phi)/sqrt(1 - D^2))
#   peak time  pi/wd = 0.32063 s,
#   peak       k*(1 + exp(-pi*D/sqrt(1 - D^2))) = 1.52662 (52.7 % overshoot)
model: SecondOrderStep
description: Step response of an underdamped second-order block
uses: [Blocks.Sources, Blocks.Continuous]
components:
  step: {type: Step, height: 1, startTime: 0}
  s: {type: SecondOrder, k: 1, w: 10, D: 0.2}
connections:
  - [step.y, s.u]
experiment: {startTime: 0, stopTime: 3, interval: 1 ms, tolerance: 1e-8}
outputs: [step.y, s.y, s.yd]
