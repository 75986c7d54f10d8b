# Events: when blocks, reinit, pre and sample (docs/netlist-reference.md, "Events").
#
# Shows: a relation in a `when` condition (h < 0) is a state event, located
# accurately; `reinit(v, -e*pre(v))` restarts the state v with a new value
# (pre(v) is its value just before the event); `when: sample(t0, T)` fires at
# t = t0, t0 + T, ... and assigns a discrete variable (held between events).
# `--event-rows` adds rows just before and just after each event.
#
# A ball dropped from h0 = 1 m bounces with restitution e = 0.8 (g = 9.81 m/s2);
# a sampler holds the height every 0.25 s. Expected result:
#   first impact at t1 = sqrt(2*h0/g) = 0.45152364 s, speed 4.4294469 m/s,
#   after it v = +3.5435575 m/s; second impact at t1 + 2*3.5435575/g = 1.1739615 s,
#   third at 1.7519117 s; between impacts h is a parabola, the peaks are
#   h0*e^2 = 0.64 m, 0.4096 m;  hs = 0 before t = 0.25 s, then h(k*0.25 s) held
#   until the next sample: hs = 0.6934375 m from 0.25 s, 0.16025223 m from 0.5 s.
model: Events
description: Bouncing ball with a sampled height
parameters:
  g: 9.81
  e: 0.8
  h0: 1
variables:
  h: {start: h0, fixed: true, unit: m}
  v: {start: 0, fixed: true, unit: m/s}
  hs: {start: 0, unit: m, description: height sampled every 0.25 s}
equations:
  - der(h) = v
  - der(v) = -g
  - when: h < 0
    do: [reinit(v, -e*pre(v))]
  - when: sample(0.25, 0.25)
    do: [hs = h]
experiment: {startTime: 0, stopTime: 2, interval: 10 ms, tolerance: 1e-8}
outputs: [h, v, hs]
