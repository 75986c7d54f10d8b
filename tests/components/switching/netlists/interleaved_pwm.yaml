# InterleavedPWM alone: n = 3 legs at f = 1 kHz with a constant duty cycle
# of 0.3, and the same modulator with the duty cycle as an input (a Constant
# of 0.3, useConstantDutyCycle = false) and its carriers started at 0.25 ms.
# Expected: every fire[k] is true for 0.3 ms of each 1 ms period; leg k rises
# at (k - 1)/3 ms + m*1 ms (pwm) and 0.25 ms later (input); notFire = not fire.
model: InterleavedPWMTiming
uses: [ElectricalMagnetic.PowerElectronics.Control, Blocks.Sources]
components:
  pwm: {type: InterleavedPWM, n: 3, f: 1 kHz, constantDutyCycle: 0.3}
  duty: {type: Constant, k: 0.3}
  input: {type: InterleavedPWM, n: 3, f: 1 kHz, useConstantDutyCycle: false, startTime: 0.25 ms}
connections:
  - [duty.y, input.dutyCycle]
experiment: {startTime: 0, stopTime: 5 ms, interval: 0.05 ms}
outputs: [pwm.fire[*], pwm.notFire[*], input.fire[*]]
