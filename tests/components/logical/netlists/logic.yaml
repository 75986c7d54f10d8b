# Blocks.Logical on a sine u = sin(2*pi*t): every switching is a state event
# located by root finding.
#   u > 0.5 on [1/12, 5/12) (+ k); u < -0.5 on (7/12, 11/12) (+ k)
#   Hysteresis(uLow -0.5, uHigh 0.5): on at 1/12, off at 7/12, on at 13/12
model: LogicSwitching
uses: [Blocks.Sources, Blocks.Logical, Blocks.Math]
components:
  sine: {type: Sine, amplitude: 1, f: 1}
  half: {type: Constant, k: 0.5}
  gt: {type: GreaterThreshold, threshold: 0.5}
  lt: {type: LessThreshold, threshold: -0.5}
  greater: {type: Greater}
  less: {type: Less}
  notGt: {type: Not}
  either: {type: Or}
  both: {type: And}
  hyst: {type: Hysteresis, uLow: -0.5, uHigh: 0.5}
  toReal: {type: BooleanToReal, realTrue: 3, realFalse: -1}
  switch: {type: Switch}
connections:
  - [sine.y, gt.u, lt.u, greater.u1, less.u1, hyst.u, switch.u1]
  - [half.y, greater.u2, less.u2, switch.u3]
  - [gt.y, notGt.u, either.u1, both.u1, switch.u2]
  - [lt.y, either.u2]
  - [notGt.y, both.u2]
  - [hyst.y, toReal.u]
experiment: {startTime: 0, stopTime: 1.5, interval: 10 ms, tolerance: 1e-8}
outputs: [sine.y, gt.y, lt.y, greater.y, less.y, notGt.y, either.y, both.y, hyst.y, toReal.y, switch.y]
