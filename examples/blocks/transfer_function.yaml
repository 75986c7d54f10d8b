# Step responses of Blocks.Continuous.TransferFunction b(s)/a(s), the
# coefficients given as vectors in descending powers of s.
#
#   lag:      b = {1},        a = {T, 1}            T = 0.2 s: a first-order lag
#   resonant: b = {w^2},      a = {1, 2*D*w, w^2}   w = 10 rad/s, D = 0.2
#   lead:     b = {2, 4},     a = {1, 3}            (2*s + 4)/(s + 3): proper, with a
#                                                   direct feed-through d = b[1]/a[1] = 2
#
# Shows: vector parameters (`a: [1, 4, 100]`), states declared from their size
# (lag.x[1], resonant.x[1..2]), MSL's controller canonical form.
#
# Expected result (unit step at t0 = 0.1 s, states starting at zero, initType NoInit):
#   lag.y      = 1 - exp(-(t - t0)/T)
#   resonant.y = 1 - exp(-D*w*s)*sin(wd*s + acos(D))/sqrt(1 - D^2),  s = t - t0,
#                wd = w*sqrt(1 - D^2) = 9.79796 rad/s: peak 1.52662 at s = pi/wd = 0.32064 s
#   lead.y     = 4/3 + 2/3*exp(-3*(t - t0)): it jumps to 2 at the step, settles at b[2]/a[2] = 4/3
# The states are those of the canonical form: resonant.x[2] = resonant.y/w^2
# (the output is b[2]*x[2] with b = {0, 0, w^2} padded), resonant.x[1] = der(resonant.x[2]).
model: TransferFunctionSteps
description: Step responses of first- and second-order and lead transfer functions
uses: [Blocks.Sources, Blocks.Continuous]
components:
  step: {type: Step, height: 1, startTime: 0.1}
  lag: {type: TransferFunction, b: [1], a: [0.2, 1]}
  resonant: {type: TransferFunction, b: [100], a: [1, 4, 100]}
  lead: {type: TransferFunction, b: [2, 4], a: [1, 3]}
connections:
  - [step.y, lag.u, resonant.u, lead.u]
experiment: {startTime: 0, stopTime: 2, interval: 1 ms, tolerance: 1e-8}
outputs: [step.y, lag.y, resonant.y, resonant.x[*], lead.y]
