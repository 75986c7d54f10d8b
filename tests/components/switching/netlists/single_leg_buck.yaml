# examples/switching/interleaved_buck.yaml with one leg (InterleavedPWM with
# n = 1 is SignalPWM): the same L = 1 mH, C = 20 uF, R = 5 Ohm and D = 0.3
# at 10 kHz, the whole 6 A load current through one inductor.
# Expected: C.v averages 30 V; inductor ripple 2.1 A peak to peak, capacitor
# ripple 2.1/(8*f*C) = 1.31 V (the interleaved converter's: 0.0625 V).
model: SingleLegBuck
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources, ElectricalMagnetic.PowerElectronics,
       ElectricalMagnetic.PowerElectronics.Control]
components:
  Vin: {type: ConstantVoltage, V: 100}
  pwm: {type: InterleavedPWM, n: 1, f: 10 kHz, constantDutyCycle: 0.3}
  leg: {type: HalfBridge}
  L: {type: Inductor, L: 1 mH, i: {start: 4.95, fixed: true}}
  C: {type: Capacitor, C: 20 uF, v: {start: 30, fixed: true}}
  R: {type: Resistor, R: 5}
  G: {type: Ground}
connections:
  - [pwm.fire[1], leg.fire]
  - [Vin.p, leg.dc_p]
  - [leg.ac, L.p]
  - [L.n, C.p, R.p]
  - [Vin.n, leg.dc_n, C.n, R.n, G.p]
experiment: {startTime: 0, stopTime: 6 ms, interval: 1 us, tolerance: 1e-7}
outputs: [C.v, L.i]
