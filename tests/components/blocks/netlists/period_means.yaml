# Blocks.Math.Mean, RootMeanSquare and Harmonic over periods of 1/f = 20 ms
# (40 ms for the ramp's mean), on a 0.7 ms grid that misses the period ends
# up to stopTime (0.7 ms and 20 ms first meet at 140 ms).
#   offsetSine = 1 + 2*sin(2*pi*50*t)          -> mean.y = 1 after each period
#   negative   = -1 + 2*sin(2*pi*50*t)         -> clipped.y = 0 (yGreaterOrEqualZero),
#                                                 unclipped.y = -1
#   sine       = 3*sin(2*pi*50*t)              -> rms.y = 3/sqrt(2)
#   ramp       = t                             -> rampMean.y = mean over the last 40 ms: 0.02, then 0.06
#   mixed      = 5*sin(2*pi*50*t) + 2*sin(2*pi*150*t + 0.6)
#                                              -> third.y_rms = sqrt(2), third.y_arg = pi/2 - 0.6
#                                                 first.y_rms = 5/sqrt(2), first.y_arg = pi/2
model: PeriodMeans
uses: [Blocks.Sources, Blocks.Math]
components:
  offsetSine: {type: Sine, amplitude: 2, f: 50, offset: 1}
  negative: {type: Sine, amplitude: 2, f: 50, offset: -1}
  sine: {type: Sine, amplitude: 3, f: 50}
  ramp: {type: Ramp, height: 10, duration: 10}
  fundamental: {type: Sine, amplitude: 5, f: 50}
  harmonic3: {type: Sine, amplitude: 2, f: 150, phase: 0.6}
  mixed: {type: Add}
  mean: {type: Mean, f: 50}
  clipped: {type: Mean, f: 50, yGreaterOrEqualZero: true}
  unclipped: {type: Mean, f: 50}
  rms: {type: RootMeanSquare, f: 50}
  rampMean: {type: Mean, f: 25}
  third: {type: Harmonic, f: 50, k: 3}
  first: {type: Harmonic, f: 50, k: 1}
connections:
  - [offsetSine.y, mean.u]
  - [negative.y, clipped.u, unclipped.u]
  - [sine.y, rms.u]
  - [ramp.y, rampMean.u]
  - [fundamental.y, mixed.u1]
  - [harmonic3.y, mixed.u2]
  - [mixed.y, third.u, first.u]
experiment: {startTime: 0, stopTime: 0.1, interval: 0.7 ms, tolerance: 1e-10}
outputs: [mean.y, clipped.y, unclipped.y, rms.y, rampMean.y, third.y_rms, third.y_arg,
          first.y_rms, first.y_arg, mean.x]
