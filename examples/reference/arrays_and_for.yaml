# Component arrays and `for` connections (docs/netlist-reference.md, "count and for").
#
# Shows: `count: N` makes instances r[1] .. r[N] (N is an expression over
# parameters, here N = 2*half); every instance gets the same modifiers;
# a connection set inside a flow list with subscripts, [V.p, r[1].p], which
# causeway accepts unquoted; and {for: "i in 1:N-1", connect: [...]} to chain
# the instances.
#
# N = 4 resistors of 250 Ohm in series (1 kOhm in all) charge C = 1 uF from a
# constant 1 V source: tau = N*Rcell*C = 1 ms. Expected result:
#   C.v = 1 - exp(-t/tau) [V]; C.v(1 ms) = 0.63212056 V;
#   the current is the same in every resistor: r[k].i = exp(-t/tau) mA.
model: ArraysAndFor
description: A chain of N resistors charging a capacitor
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources]
parameters:
  half: 2
  N: 2*half
  Rcell: 250 Ohm
components:
  V: {type: ConstantVoltage, V: 1}
  r: {type: Resistor, count: N, R: Rcell}
  C: {type: Capacitor, C: 1 uF, v: {start: 0, fixed: true}}
  G: {type: Ground}
connections:
  - [V.p, r[1].p]
  - {for: "i in 1:N-1", connect: [r[i].n, r[i+1].p]}
  - [r[N].n, C.p]
  - [C.n, V.n, G.p]
experiment: {startTime: 0, stopTime: 5 ms, interval: 10 us}
outputs: [C.v, r[*].i]
