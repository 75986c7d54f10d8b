# A user-defined component with no C++: CubicResistor extends
# ElectricalMagnetic.Analog.Interfaces.OnePort (so it has p, n, v, i and the
# OnePort equations) and adds two parameters and its law v = R0*i + k*i^3.
#
# Circuit: a 2 V source feeds the cubic resistor and, in parallel, an RC branch
# (R = 1 kOhm, C = 1 uF, C.v(0) = 0).
#
# Expected result:
#   Rnl.i = 1 A and Rnl.v = 2 V at all times (the one real root of
#   i + i^3 = 2, found by the nonlinear solver);
#   C.v = 2*(1 - exp(-t/1 ms)) [V], R.i = 2 mA*exp(-t/1 ms);
#   V.i = -(Rnl.i + R.i) = -(1 + 0.002*exp(-t/1 ms)) [A] (the source delivers it).
# e.g. C.v(1 ms) = 1.2642411 V, C.v(5 ms) = 1.9865241 V.
model: ExtendsComponent
description: A custom nonlinear resistor defined in the netlist by extending OnePort
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources]
models:
  CubicResistor:
    description: Resistor with a cubic law v = R0*i + k*i^3
    extends: ElectricalMagnetic.Analog.Interfaces.OnePort
    parameters:
      R0: {value: 1, unit: Ohm, description: small-signal resistance at i = 0}
      k: {value: 1, unit: V/A3, description: cubic coefficient}
    equations:
      - v = R0*i + k*i^3
components:
  V: {type: ConstantVoltage, V: 2}
  Rnl: {type: CubicResistor}
  R: {type: Resistor, R: 1 kOhm}
  C: {type: Capacitor, C: 1 uF}
  G: {type: Ground}
connections:
  - [V.p, Rnl.p, R.p]
  - [R.n, C.p]
  - [V.n, Rnl.n, C.n, G.p]
initial:
  - C.v = 0
experiment: {startTime: 0, stopTime: 5 ms, interval: 10 us, tolerance: 1e-6}
outputs: [Rnl.v, Rnl.i, C.v, R.i, V.i]
