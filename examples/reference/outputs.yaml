# Outputs (docs/netlist-reference.md, "outputs").
#
# Shows: `outputs` picks the result's columns, after `time`, in the order
# given: exact names (C.v), derivatives (der(C.v)), and `*` patterns, which
# match any run of characters (dots and brackets included) and expand in
# declaration order: `cell[*].C1.v` is every cell's capacitor voltage, `*.i`
# every variable named i. A parameter named exactly (cell[1].R1.R) is a
# constant column: the value the run used, --set included; patterns match
# variables only. Without `outputs` every variable is written. The command
# line's --outputs replaces the list.
#
# Three RC cells in a ladder (each R = 1 kOhm, C = 1 uF) on a 1 V source.
# Expected result: columns time, V.i, der(cell[1].C1.v), cell[1].C1.v,
# cell[2].C1.v, cell[3].C1.v, then the currents named by *.R1.i, then
# cell[1].R1.R = 1000 in every row;
# der(cell[1].C1.v)(0) = 1 V / (1 kOhm * 1 uF) = 1000 V/s.
model: Outputs
description: Choosing and ordering the result columns
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources]
models:
  Cell:
    uses: [ElectricalMagnetic.Analog.Basic]
    components:
      R1: {type: Resistor, R: 1 kOhm}
      C1: {type: Capacitor, C: 1 uF, v: {start: 0, fixed: true}}
    connections:
      - [R1.n, C1.p]
    connectors: {p: R1.p, n: R1.n, g: C1.n}
parameters:
  N: 3
components:
  V: {type: ConstantVoltage, V: 1}
  cell: {type: Cell, count: N}
  G: {type: Ground}
connections:
  - [V.p, cell[1].p]
  - {for: "i in 1:N-1", connect: [cell[i].n, cell[i+1].p]}
  - {for: "i in 1:N", connect: [cell[i].g, G.p]}
  - [V.n, G.p]
experiment: {startTime: 0, stopTime: 10 ms, interval: 10 us}
outputs: [V.i, der(cell[1].C1.v), "cell[*].C1.v", "*.R1.i", cell[1].R1.R]
