# Series RLC circuit driven by a 10 V step at t = 0: an underdamped oscillation.
#
# Shows: two states (C.v, L.i) fixed by initial equations, a second-order response.
#
# Expected result. With alpha = R/(2L) = 500 1/s, w0 = 1/sqrt(L*C) = 3162.2777 rad/s,
# wd = sqrt(w0^2 - alpha^2) = 3122.4990 rad/s (damping ratio 0.1581, period
# 2*pi/wd = 2.0122 ms), V = 10 V, C.v(0) = 0, L.i(0) = 0:
#   C.v(t) = V*(1 - exp(-alpha*t)*(cos(wd*t) + alpha/wd*sin(wd*t)))   [V]
#   L.i(t) = V/(wd*L)*exp(-alpha*t)*sin(wd*t)                         [A]
# e.g. first peak at t = pi/wd = 1.006115 ms with C.v = 16.046791 V;
# C.v(2 ms) = 6.3463775 V, C.v(5 ms) = 10.804583 V, C.v(10 ms) = 9.9358926 V;
# L.i(1 ms) = 3.7086267e-3 A, L.i(2 ms) = -4.4979716e-3 A;
# largest current 0.25223450 A at t = 0.452207 ms.
model: SeriesRLC
description: Series RLC circuit, underdamped step response
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources]
parameters:
  R0: {value: 10 Ohm, description: series resistance}
  L0: {value: 10 mH, description: inductance}
  C0: {value: 10 uF, description: capacitance}
components:
  V: {type: StepVoltage, V: 10, startTime: 0}
  R: {type: Resistor, R: R0}
  L: {type: Inductor, L: L0}
  C: {type: Capacitor, C: C0}
  G: {type: Ground}
connections:
  - [V.p, R.p]
  - [R.n, L.p]
  - [L.n, C.p]
  - [C.n, V.n, G.p]
initial:
  - C.v = 0
  - L.i = 0
experiment: {startTime: 0, stopTime: 10 ms, interval: 10 us, tolerance: 1e-6}
outputs: [C.v, L.i]
