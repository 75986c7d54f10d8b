# A ball dropped from h0 bounces on the floor, losing speed by the
# coefficient of restitution e at each impact: a state event (h < 0) located
# by root finding and a reinit of the velocity.
#
# Expected (free fall between impacts, g = 9.81):
#   first impact at t1 = sqrt(2*h0/g) = 0.45152 s with v = -g*t1 = -4.4294 m/s
#   impact k+1 follows impact k after 2*e^k*t1; apex k at height e^(2k)*h0
#   (0.64 m, 0.4096 m, ...); the impacts accumulate at t1*(1 + 2e/(1 - e)) = 4.064 s
model: BouncingBall
description: A ball bouncing on the floor with restitution 0.8
parameters:
  g: {value: 9.81, unit: m/s2, description: gravity}
  e: {value: 0.8, description: coefficient of restitution}
  h0: {value: 1, unit: m, description: drop height}
variables:
  h: {start: h0, fixed: true, unit: m}
  v: {start: 0, fixed: true, unit: m/s}
equations:
  - der(h) = v
  - der(v) = -g
  - when: h < 0
    do: ["reinit(v, -e*pre(v))"]
experiment: {startTime: 0, stopTime: 3, interval: 1 ms, tolerance: 1e-8}
outputs: [h, v]
