# The experiment (docs/netlist-reference.md, "experiment").
#
# Shows: startTime, stopTime, interval (the output step: one row at
# startTime + k*interval, the last at stopTime), tolerance (relative) and
# maxStep (the largest step the solver may take). Values are seconds or
# time quantities. The command line overrides each one (--stop-time,
# --interval, --tolerance, --max-step, --start-time).
#
# A sine source of 50 Hz and 1 V through R = 10 Ohm into C = 100 uF
# (tau = 1 ms, small against the 20 ms period); the run starts at 1 s.
# Expected result: 21 rows (t = 1 s .. 1.02 s every 1 ms);
# after the start transient C.v follows the source with gain
# 1/sqrt(1 + (w*tau)^2) = 0.95393 and a lag of atan(w*tau) = 0.30459 rad.
model: Experiment
description: Run settings of a simulation
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources]
components:
  V: {type: SineVoltage, V: 1, f: 50 Hz}
  R: {type: Resistor, R: 10}
  C: {type: Capacitor, C: 100 uF}
  G: {type: Ground}
connections:
  - [V.p, R.p]
  - [R.n, C.p]
  - [C.n, V.n, G.p]
initial:
  - C.v = 0
experiment: {startTime: 1 s, stopTime: 1.02, interval: 1 ms, tolerance: 1e-7, maxStep: 0.5 ms}
outputs: [V.v, C.v]
