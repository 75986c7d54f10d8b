# Discrete blocks on the ramp u = t (Ramp height 2, duration 2):
#   Sampler and ZeroOrderHold (T = 0.1): y = 0.1*k on [0.1*k, 0.1*(k+1))
#   UnitDelay behind the hold (T = 0.1, y_start = -1): y = 0.1*(k-1), -1 on [0, 0.1)
model: SampledRamp
uses: [Blocks.Sources, Blocks.Discrete]
components:
  ramp: {type: Ramp, height: 2, duration: 2}
  sampler: {type: Sampler, samplePeriod: 0.1}
  hold: {type: ZeroOrderHold, samplePeriod: 0.1}
  delay: {type: UnitDelay, samplePeriod: 0.1, y_start: -1}
connections:
  - [ramp.y, sampler.u, hold.u]
  - [hold.y, delay.u]
experiment: {startTime: 0, stopTime: 1, interval: 5 ms, tolerance: 1e-8}
outputs: [ramp.y, sampler.y, hold.y, delay.y]
