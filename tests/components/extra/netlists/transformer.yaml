# A 10 V, 50 Hz sine through an ideal transformer n = 2 into a 5 Ohm resistor:
#   v2 = v1/2, i1 = -i2/2, v1*i1 + v2*i2 = 0.
model: TransformerLoad
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources, ElectricalMagnetic.Analog.Ideal]
components:
  V: {type: SineVoltage, V: 10, f: 50}
  T: {type: IdealTransformer, n: 2}
  R: {type: Resistor, R: 5}
  G: {type: Ground}
connections:
  - [V.p, T.p1]
  - [T.p2, R.p]
  - [V.n, T.n1, T.n2, R.n, G.p]
experiment: {startTime: 0, stopTime: 40 ms, interval: 0.1 ms, tolerance: 1e-8}
outputs: [V.v, V.i, T.v1, T.i1, T.v2, T.i2, R.v, R.i]
