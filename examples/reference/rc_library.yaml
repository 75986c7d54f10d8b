# A netlist used as a library by import.yaml (docs/netlist-reference.md, "import").
#
# Shows: a file's `models` become usable types in any netlist that imports the
# file. The file is a complete netlist as well (here a demo of its own model),
# so it can be simulated and checked on its own.
#
# Expected result of this file alone: one RCStage (R = 1 kOhm, C = 1 uF) on a
# 1 V source, stage.C1.v = 1 - exp(-t/1 ms); stage.C1.v(1 ms) = 0.63212056 V.
model: RCLibraryDemo
description: Library of RC stages, with a demo circuit
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources]
models:
  RCStage:
    description: Series R into a shunt C to the g pin, C starting empty
    uses: [ElectricalMagnetic.Analog.Basic]
    parameters: {R: 1 kOhm, C: 1 uF}
    components:
      R1: {type: Resistor, R: R}
      C1: {type: Capacitor, C: C, v: {start: 0, fixed: true}}
    connections:
      - [R1.n, C1.p]
    connectors: {p: R1.p, n: R1.n, g: C1.n}
components:
  V: {type: ConstantVoltage, V: 1}
  stage: {type: RCStage}
  G: {type: Ground}
connections:
  - [V.p, stage.p]
  - [V.n, stage.g, G.p]
experiment: {startTime: 0, stopTime: 5 ms, interval: 10 us}
outputs: [stage.C1.v]
