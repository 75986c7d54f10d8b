# A relay without hysteresis holding x at 0: the control u = -1 when x > 0,
# +1 otherwise. Once x reaches 0 the relay switches at every step (Zeno /
# chattering): Causeway stops the run with exit status 3 and names the
# relation, its component and its line, suggesting hysteresis or noEvent.
#
# Expected: x falls linearly from 0.5 (x = 0.5 - t) and reaches 0 at t = 0.5 s;
# the run stops there as chattering.
# expect-exit: 3
# expect-line: none
# expect-message: chattering
# expect-message: x > 0
# expect-message: relay_chattering.yaml:22
# expect-message: hysteresis
# expect-message: noEvent
model: RelayChattering
description: A relay without hysteresis at equilibrium chatters
variables:
  x: {start: 0.5, fixed: true}
  u: {}
equations:
  - der(x) = u
  - u = if x > 0 then -1 else 1
experiment: {startTime: 0, stopTime: 2, interval: 10 ms}
outputs: [x, u]
