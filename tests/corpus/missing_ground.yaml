# An RC circuit without a Ground: every potential is free up to a constant,
# so the system is structurally singular. The error says so and names the
# circuit's variables left free (C.v among them).
# expect-exit: 1
# expect-line: any
# expect-message: structurally singular
# expect-message: C.v
model: MissingGround
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources]
components:
  V: {type: ConstantVoltage, V: 1}
  R: {type: Resistor, R: 1 kOhm}
  C: {type: Capacitor, C: 1 uF}
connections:
  - [V.p, R.p]
  - [R.n, C.p]
  - [C.n, V.n]
experiment: {stopTime: 1 ms}
