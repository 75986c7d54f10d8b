# Quoting (docs/netlist-reference.md, "YAML and Modelica text").
#
# Shows: the same circuit as arrays_and_for.yaml written in strict YAML:
# every string with brackets or commas is quoted, and one connection set is a
# block sequence. Plain YAML would split an unquoted [V.p, r[1].p] at the inner
# brackets; causeway pre-processes flow sequences so the unquoted form works
# too, but quotes are always safe (and needed by other YAML tools).
#
# Expected result: as arrays_and_for.yaml, C.v = 1 - exp(-t/1 ms) [V];
# C.v(1 ms) = 0.63212056 V.
model: Quoting
description: Strict-YAML spelling of subscripts, equations and for headers
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources]
parameters:
  N: 4
  Rcell: "250 Ohm"
components:
  V: {type: ConstantVoltage, V: 1}
  r: {type: Resistor, count: N, R: Rcell}
  C: {type: Capacitor, C: "1 uF", v: {start: 0, fixed: true}}
  G: {type: Ground}
connections:
  - ["V.p", "r[1].p"]
  - {for: "i in 1:N-1", connect: ["r[i].n", "r[i+1].p"]}
  - - "r[N].n"
    - C.p
  - [C.n, V.n, G.p]
experiment: {startTime: 0, stopTime: 5 ms, interval: 10 us}
outputs: ["C.v", "r[*].i"]
