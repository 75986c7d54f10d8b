# A sampled PI speed controller: a first-order plant Tp*der(w) = u - w
# (a motor with its load, time constant 0.1 s) under a discrete PI law in
# velocity form, updated every Ts = 1 ms in a when block on sample(0, Ts).
#
# Expected: with Kp = 2 and Ki = 20 the PI zero cancels the plant pole
# (Kp/Ki = Tp), so the loop behaves like w = r*(1 - exp(-t/tau)) with
# tau = Tp/Kp = 0.05 s (up to the 1 ms sampling): within 1 % of the set
# point after about 0.23 s; zero error at the end (integral action);
# exactly one controller update per sample period (999 events in 1 s).
model: SampledPI
description: A first-order plant under a discrete PI controller sampled at 1 kHz
parameters:
  Ts: {value: 1 ms, description: sample period}
  Kp: {value: 2, description: proportional gain}
  Ki: {value: 20, unit: 1/s, description: integral gain}
  Tp: {value: 0.1, unit: s, description: plant time constant}
  r: {value: 1, description: set point}
variables:
  w: {start: 0, fixed: true, description: plant output (speed)}
  u: {start: 0, description: "controller output, held between samples"}
  e: {start: 0, description: control error at the last sample}
equations:
  - Tp*der(w) = u - w
  - when: sample(0, Ts)
    do: ["e = r - w", "u = pre(u) + Kp*(e - pre(e)) + Ki*Ts*e"]
experiment: {startTime: 0, stopTime: 1, interval: 10 ms}
outputs: [w, u, e]
