# TriggeredSampler on u = time, triggered by SampleTrigger(period 0.25, startTime 0.05):
#   y = 0 (y_start) before 0.05, then 0.05 + 0.25*k on [0.05 + 0.25*k, 0.05 + 0.25*(k+1)).
model: TriggeredRamp
uses: [Blocks.Sources, Blocks.Discrete]
components:
  ramp: {type: Ramp, height: 10, duration: 10}
  trig: {type: SampleTrigger, period: 0.25, startTime: 0.05}
  ts: {type: TriggeredSampler}
connections:
  - [ramp.y, ts.u]
  - [trig.y, ts.trigger]
experiment: {startTime: 0, stopTime: 1.2, interval: 5 ms, tolerance: 1e-8}
outputs: [ramp.y, ts.y]
