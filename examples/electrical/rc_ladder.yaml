# RC ladder of N cells built from a sub-model array (NETLIST.md section 1.4),
# charged from a constant 1 V source; the far end is open.
#
# Shows: `models` (a sub-model with its own parameters and `connectors`),
# `count: N`, `for` connections, a variable modifier (C1.v start 0, fixed)
# inside the cell, `*` patterns in `outputs`, and `--set N=...`.
#
# Expected result (N = 10, each cell R = 1 Ohm, C = 1 mF, so RC = 1 ms):
# every cell[k].C1.v rises monotonically from 0 to 1 V, the cells nearer the
# source first. The slowest mode of the open-ended ladder has the time constant
#   tau_1 = R*C / (2*(1 - cos(pi/(2N + 1)))) = 44.766 ms,
# so by t = 0.5 s all voltages are within 2e-5 V of 1 V. Reference values
# (RK4 with step 10 us):
#     t [s]   cell[1].C1.v  cell[5].C1.v  cell[10].C1.v
#     0.01    0.822726      0.264289      0.041449
#     0.05    0.937999      0.717074      0.585246
#     0.1     0.979711      0.907407      0.864250
#     0.2     0.997827      0.990082      0.985459
#     0.5     0.999997      0.999988      0.999982
model: RCLadder
description: RC ladder of N cells charged from a constant voltage
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources]
models:
  RCCell:
    description: One ladder cell, a series resistor and a shunt capacitor
    uses: [ElectricalMagnetic.Analog.Basic]
    parameters: {R: 1, C: 1 mF}
    components:
      R1: {type: Resistor, R: R}
      C1: {type: Capacitor, C: C, v: {start: 0, fixed: true}}
    connections:
      - [R1.n, C1.p]
    connectors: {p: R1.p, n: R1.n, g: C1.n}
parameters:
  N: {value: 10, description: number of cells}
components:
  V: {type: ConstantVoltage, V: 1}
  G: {type: Ground}
  cell: {type: RCCell, count: N}
connections:
  - [V.p, cell[1].p]
  - [V.n, G.p]
  - {for: "i in 1:N-1", connect: [cell[i].n, cell[i+1].p]}
  - {for: "i in 1:N", connect: [cell[i].g, G.p]}
experiment: {startTime: 0, stopTime: 0.5, interval: 0.5 ms, tolerance: 1e-6}
outputs: [cell[*].C1.v]
