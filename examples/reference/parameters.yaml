# Parameters (docs/netlist-reference.md, "parameters").
#
# Shows: the short form `name: value` and the attribute form
# {value, unit, description, min, max}; a parameter with a declared unit takes
# quantities of that dimension; `type: Integer` for a count. Any top-level
# parameter can be changed at run time with --set (try --set tau=2ms).
#
# A first-order lag written with model-level equations only:
#   tau*der(x) = u - x,  u = 1 (a constant input), x(0) = 0.
# Expected result: x = 1 - exp(-t/tau) with tau = 1 ms; x(1 ms) = 0.63212056,
# x(5 ms) = 0.99326205.
model: Parameters
description: The forms of a parameter declaration
parameters:
  u: 1                                       # short form: a number (SI)
  tau: {value: 1 ms, unit: s, min: 0, description: time constant}
  order: {value: 1, type: Integer, description: order of the lag (documentation only)}
variables:
  x: {start: 0, fixed: true}
equations:
  - tau*der(x) = u - x
experiment: {startTime: 0, stopTime: 5 ms, interval: 50 us, tolerance: 1e-8}
outputs: [x]
