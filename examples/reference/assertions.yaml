# Assertions (docs/netlist-reference.md, "Equations").
#
# Shows: assert(condition, "message") as an entry of `equations`. The
# condition's relations are zero-crossing functions, so the instant it fails
# is located like any event. AssertionLevel.warning reports it and goes on;
# the default level (error) stops the run there with exit status 3, and the
# rows up to that instant stay in the result.
#
# An RC charge (R = 1 kOhm, C = 1 uF, 10 V): C.v = 10 (1 - exp(-t/RC)).
# Expected result: one warning, "capacitor above 2 V", at
# t = -RC ln(0.8) = 0.2231 ms, and the run completes (C.v(5 ms) = 9.933 V).
# With --set Vmax=5 the error assertion stops the run at
# t = -RC ln(0.5) = 0.6931 ms.
model: Assertions
description: An RC charge watched by two assertions
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources]
parameters:
  Vmax: {value: 12, description: largest capacitor voltage allowed}
components:
  V: {type: ConstantVoltage, V: 10}
  R: {type: Resistor, R: 1 kOhm}
  C: {type: Capacitor, C: 1 uF, v: {start: 0, fixed: true}}
  G: {type: Ground}
connections:
  - [V.p, R.p]
  - [R.n, C.p]
  - [C.n, V.n, G.p]
equations:
  - assert(C.v < Vmax, "capacitor voltage above Vmax")
  - assert(C.v < 2, "capacitor above 2 V", AssertionLevel.warning)
experiment: {stopTime: 5 ms, interval: 0.1 ms}
outputs: [C.v]
