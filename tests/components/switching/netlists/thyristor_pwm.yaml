# A 10 V, 50 Hz source drives a thyristor and a GTO thyristor, each into its
# own 10 Ohm resistor, both fired by a 50 Hz PWM of duty 0.1 starting at
# 2.5 ms: fire is true from 0 to 2.5 ms (carrier 0 before startTime), then
# from 2.5 + 20k ms to 4.5 + 20k ms. The thyristor latches until its current
# reverses (10 + 20k ms); the GTO conducts only while fired.
model: ThyristorPWM
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources, ElectricalMagnetic.Analog.Ideal,
       ElectricalMagnetic.PowerElectronics.Control, Blocks.Sources]
components:
  source: {type: SineVoltage, V: 10, f: 50}
  duty: {type: Constant, k: 0.1}
  pwm: {type: SignalPWM, f: 50, startTime: 2.5 ms}
  T1: {type: IdealThyristor}
  T2: {type: IdealGTOThyristor}
  R1: {type: Resistor, R: 10}
  R2: {type: Resistor, R: 10}
  G: {type: Ground}
connections:
  - [duty.y, pwm.dutyCycle]
  - [pwm.fire, T1.fire, T2.fire]
  - [source.p, T1.p, T2.p]
  - [T1.n, R1.p]
  - [T2.n, R2.p]
  - [source.n, R1.n, R2.n, G.p]
experiment: {startTime: 0, stopTime: 45 ms, interval: 0.11 ms, tolerance: 1e-8}
outputs: [source.v, R1.i, R2.i, pwm.fire]
