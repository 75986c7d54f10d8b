# Sub-models and their connectors (docs/netlist-reference.md, "models and connectors").
#
# Shows: `models` defines reusable types in the file. A sub-model has the keys
# of a netlist; its `connectors` say what it shows outside:
#   - a value naming an inner connector (`p: R1.p`) exposes that connector;
#   - a mapping with a `type` declares a new connector that the sub-model's own
#     equations use (the Conductance model has no components at all).
# An instance sets the sub-model's parameters (`R: 2 kOhm, C: 2 uF`), which
# its inner components see through their bindings (R1: {R: R}).
#
# Two RC low-passes in parallel on a 1 V source, each closed to ground, and a
# Conductance of G = 1 mS across the source (it draws 1 mA, no dynamics).
# Expected result:
#   lp1 (R = 1 kOhm, C = 1 uF):  lp1.C1.v = 1 - exp(-t/1 ms)
#   lp2 (R = 2 kOhm, C = 2 uF):  lp2.C1.v = 1 - exp(-t/4 ms)
#   g.i = 1 mA;  e.g. lp1.C1.v(1 ms) = 0.63212056, lp2.C1.v(4 ms) = 0.63212056.
model: SubmodelsAndConnectors
description: Sub-models exposing inner connectors and declaring their own
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources]
models:
  LowPass:
    description: Series R, shunt C, with the ground side shown as g
    uses: [ElectricalMagnetic.Analog.Basic]
    parameters:
      R: {value: 1 kOhm, unit: Ohm}
      C: {value: 1 uF, unit: F}
    components:
      R1: {type: Resistor, R: R}
      C1: {type: Capacitor, C: C, v: {start: 0, fixed: true}}
    connections:
      - [R1.n, C1.p]
    connectors: {p: R1.p, g: C1.n}
  Conductance:
    description: A linear conductance written as equations on its own pins
    parameters:
      G: {value: 1 mS, unit: S}
    connectors:
      a: {type: ElectricalMagnetic.Analog.Interfaces.Pin}
      b: {type: ElectricalMagnetic.Analog.Interfaces.Pin}
    variables:
      i: {unit: A}
    equations:
      - i = G*(a.v - b.v)
      - a.i = i
      - b.i = -i
components:
  V: {type: ConstantVoltage, V: 1}
  lp1: {type: LowPass}
  lp2: {type: LowPass, R: 2 kOhm, C: 2 uF}
  g: {type: Conductance}
  G: {type: Ground}
connections:
  - [V.p, lp1.p, lp2.p, g.a]
  - [V.n, lp1.g, lp2.g, g.b, G.p]
experiment: {startTime: 0, stopTime: 10 ms, interval: 10 us}
outputs: [lp1.C1.v, lp2.C1.v, g.i]
