# Derivative (k = 1, T = 10 ms) of a ramp of slope 0.5 starting at t = 0:
# y = 0.5*(1 - exp(-t/T)) while the ramp rises (until 4 s), tending to the slope.
model: DerivativeRamp
uses: [Blocks.Sources, Blocks.Continuous]
components:
  ramp: {type: Ramp, height: 2, duration: 4}
  derivative: {type: Derivative, k: 1, T: 10 ms}
connections:
  - [ramp.y, derivative.u]
experiment: {startTime: 0, stopTime: 3, interval: 5 ms, tolerance: 1e-8}
outputs: [ramp.y, derivative.y]
