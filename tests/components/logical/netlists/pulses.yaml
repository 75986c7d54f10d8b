# Pulse sources, edges at known instants:
#   Pulse(amplitude 2, width 30, period 0.2, nperiod 3, offset 1, startTime 0.1):
#     3 on [0.1 + 0.2k, 0.16 + 0.2k) for k = 0, 1, 2, else 1
#   BooleanPulse(width 25, period 0.4, startTime 0.2): true on [0.2 + 0.4k, 0.3 + 0.4k)
#   BooleanStep(startTime 0.35, startValue true): false from 0.3525 on
#   BooleanConstant(k false)
model: Pulses
uses: [Blocks.Sources]
components:
  pulse: {type: Pulse, amplitude: 2, width: 30, period: 0.2, nperiod: 3, offset: 1, startTime: 0.1}
  boolPulse: {type: BooleanPulse, width: 25, period: 0.4, startTime: 0.2}
  boolStep: {type: BooleanStep, startTime: 0.3525, startValue: true}
  off: {type: BooleanConstant, k: false}
experiment: {startTime: 0, stopTime: 1.2, interval: 5 ms, tolerance: 1e-8}
outputs: [pulse.y, boolPulse.y, boolStep.y, off.y]
