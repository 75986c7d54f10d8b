# RC ladder benchmark (bench/README.md): the circuit handwritten_ida.c and
# make_spice.sh build by hand. Run with a size and the last cell's voltage:
#   causeway simulate bench/rc_ladder/ladder.yaml --set N=10000 \
#       --outputs 'cell[1].C1.v,cell[10000].C1.v' --stats
# (an output pattern cannot name "the last cell", so the script passes it).
# Names with brackets are quoted inside [...]: YAML reads an unquoted `[` in a
# flow sequence as a nested list.
model: RCLadder
description: N cells of 1 kOhm and 1 uF charged from 1 V; benchmark against IDA and ngspice
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources]
models:
  RCCell:
    description: R1 from p to n, C1 from n to g
    uses: [ElectricalMagnetic.Analog.Basic]
    parameters: {R: 1 kOhm, C: 1 uF}
    components:
      R1: {type: Resistor, R: R}
      C1: {type: Capacitor, C: C, v: {start: 0, fixed: true}}
    connections:
      - [R1.n, C1.p]
    connectors: {p: R1.p, n: R1.n, g: C1.n}
parameters:
  N: {value: 1000, description: number of RC cells}
components:
  V: {type: ConstantVoltage, V: 1}
  G: {type: Ground}
  cell: {type: RCCell, count: N}
connections:
  - [V.p, "cell[1].p"]
  - [V.n, G.p]
  - {for: "i in 1:N-1", connect: ["cell[i].n", "cell[i+1].p"]}
  - {for: "i in 1:N", connect: ["cell[i].g", G.p]}
experiment: {startTime: 0, stopTime: 10 ms, interval: 0.1 ms, tolerance: 1e-6}
outputs: ["cell[1].C1.v"]
