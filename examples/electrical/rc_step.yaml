# RC low-pass charged by a voltage step: the netlist of NETLIST.md section 1.
#
# Shows: parameters with quantity strings, `uses`, a three-way connection set,
# an initial equation and an experiment.
#
# Expected result (tau = R0*C0 = 1 ms, step of 10 V at t0 = 1 ms):
#   C.v = 0                                  for t < t0
#   C.v = 10*(1 - exp(-(t - t0)/tau))  [V]   for t >= t0
#   R.i = 10 V/R0 * exp(-(t - t0)/tau) [A]   for t >= t0 (0 before)
# e.g. C.v(2 ms) = 6.3212056 V, C.v(10 ms) = 9.9987659 V, R.i(10 ms) = 1.2341e-6 A.
model: RCStep
description: RC low-pass charged by a voltage step
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources]
parameters:
  R0: {value: 1 kOhm, description: series resistance}
  C0: 1 uF
components:
  V: {type: StepVoltage, V: 10, startTime: 1 ms}
  R: {type: Resistor, R: R0}
  C: {type: Capacitor, C: C0}
  G: {type: Ground}
connections:
  - [V.p, R.p]
  - [R.n, C.p]
  - [C.n, V.n, G.p]          # three or more connectors form one connection set
initial:
  - C.v = 0
experiment: {startTime: 0, stopTime: 10 ms, interval: 10 us, tolerance: 1e-6}
outputs: [C.v, R.i]
