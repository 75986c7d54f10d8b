# PulseVoltage into a resistor: 3 pulses of 6 V (offset 1 V + V 5 V), 30 % of
# a 1 ms period from 0.5 ms on. Edges at 0.5, 0.8, 1.5, 1.8, 2.5, 2.8 ms are
# sample() time events, hit exactly; after the third period v stays 1 V.
model: PulseResistor
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources]
components:
  source: {type: PulseVoltage, V: 5, width: 30, period: 1 ms, nperiod: 3, offset: 1, startTime: 0.5 ms}
  R: {type: Resistor, R: 10}
  G: {type: Ground}
connections:
  - [source.p, R.p]
  - [source.n, R.n, G.p]
experiment: {startTime: 0, stopTime: 5 ms, interval: 0.11 ms, tolerance: 1e-8}
outputs: [source.v, R.i]
