# Half-wave rectifier: a 10 V, 50 Hz sine source feeds an RC load through an
# ideal diode (MSL curve-parameter form, Ron = Goff = 1e-5). The diode's
# switching instants are state events (off = s < 0) located by root finding.
#
# Expected (hand calculation, omega = 100*pi, R*C = 0.1 s, ideal diode):
# - the diode stops conducting when the source falls faster than the RC decay,
#   omega*V*cos(omega*t) = -V*sin(omega*t)/(R*C):
#     omega*t_off = pi - atan(omega*R*C) = 1.60262 rad, t_off = 5.1013 ms
#     (after the peak at 5 ms) with C.v(t_off) = V*sin(omega*t_off) = 9.9949 V;
# - then C.v = 9.9949*exp(-(t - t_off)/(R*C)) until it meets the sine again:
#     9.9949*exp(-(t_on - t_off)/0.1) = 10*sin(omega*t_on), t_on = 23.142 ms,
#     C.v(t_on) = 8.3450 V;
# - so the diode conducts from 3.142 ms to 5.101 ms of every 20 ms period
#   (from the first cycle on: C starts at 1 V, is caught up by the source at
#   t = 0.32 ms and follows it to the peak), and the
#   ripple is V - 8.3450 = 1.655 V (C follows the source over its
#   peak of 10 V at 5 ms) (the usual estimate
#   V/(f*R*C) = 2 V overestimates it).
model: HalfWaveRectifier
description: Sine source, ideal diode, RC load
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources, ElectricalMagnetic.Analog.Ideal]
components:
  source: {type: SineVoltage, V: 10, f: 50}
  D: {type: IdealDiode}
  R: {type: Resistor, R: 100}
  C: {type: Capacitor, C: 1 mF, v: {start: 1, fixed: true}}
  G: {type: Ground}
connections:
  - [source.p, D.p]
  - [D.n, R.p, C.p]
  - [source.n, R.n, C.n, G.p]
experiment: {startTime: 0, stopTime: 0.1, interval: 20 us, tolerance: 1e-6}
outputs: [source.v, C.v, D.i, D.off]
