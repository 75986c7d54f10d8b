# The event iteration solves the continuous equations between its rounds
# (Modelica 8.6). At x = 0.5 the first round sets b; y, the root of the
# implicit y + y^3 = 2 (not solvable symbolically, so a solver unknown),
# becomes 1 only once the continuous part is solved with b set; the second
# round (pre(b) now true) fires the second when, which must see y = 1:
# n = 10. Evaluating that round with y still at its left limit 0 gives n = 20.
model: EventRounds
variables:
  x: {start: 0, fixed: true}
  y: {}
  n: {start: 0}
  b: {start: 0}
equations:
  - der(x) = 1
  - when: x >= 0.5
    do: [b = 1]
  - y + y^3 = if b > 0.5 then 2 else 0
  - when: pre(b) > 0.5
    do: [n = if y > 0.5 then 10 else 20]
experiment: {stopTime: 1, interval: 0.25}
