# A signal delayed by a fixed time (Blocks.Nonlinear.FixedDelay).
#
# Shows: y = delay(u, delayTime): the input's history is recorded while the
# model runs; before startTime + delayTime the output holds u(startTime).
# A 1 Hz sine of amplitude 2 delayed by 0.3 s: y = 0 up to 0.3 s, then
# y(t) = 2 sin(2 pi (t - 0.3)); e.g. y(0.4) = u(0.1) = 1.1755705.
# A delay inside a feedback loop: examples' companion test
# tests/components/blocks/delay_test.cpp solves x' = -x(t - 1) as well.
model: FixedDelayExample
description: A 1 Hz sine delayed by 0.3 s
uses: [Blocks.Sources, Blocks.Nonlinear]
components:
  source: {type: Sine, f: 1, amplitude: 2}
  delay: {type: FixedDelay, delayTime: 0.3}
connections:
  - [source.y, delay.u]
experiment: {stopTime: 2, interval: 10 ms, tolerance: 1e-8}
outputs: [source.y, delay.y]
