# --set: changing parameters at run time (docs/netlist-reference.md, "--set").
#
# Shows: `causeway simulate set_overrides.yaml --set N=4` changes a top-level
# parameter, including one that sizes an array (counts and `for` ranges see
# the new value); `--set R.R=2kOhm` changes a component's parameter, replacing
# its binding (R: R0) in the netlist. Values are numbers (SI) or quantities.
#
# N capacitors of C0 = 1 uF in parallel are charged through R = R0 = 1 kOhm
# from 1 V: tau = R*N*C0. Expected result as written (N = 1): tau = 1 ms,
# c[1].v(1 ms) = 0.63212056 V; with --set N=4, tau = 4 ms and
# c[k].v(4 ms) = 0.63212056 V for every k.
model: SetOverrides
description: Parameters meant to be changed with --set
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources]
parameters:
  N: {value: 1, type: Integer, description: number of parallel capacitors}
  R0: {value: 1 kOhm, unit: Ohm}
  C0: {value: 1 uF, unit: F}
components:
  V: {type: ConstantVoltage, V: 1}
  R: {type: Resistor, R: R0}
  c: {type: Capacitor, count: N, C: C0}
  G: {type: Ground}
connections:
  - [V.p, R.p]
  - {for: "i in 1:N", connect: [R.n, c[i].p]}
  - {for: "i in 1:N", connect: [c[i].n, G.p]}
  - [V.n, G.p]
initial:
  - c[1].v = 0      # parallel capacitors share one voltage: one state, one condition
experiment: {startTime: 0, stopTime: 20 ms, interval: 10 us}
outputs: ["c[*].v", R.i]
