# Half-wave rectifier whose smoothing capacitor starts uncharged: the circuit of
# half_wave_rectifier.yaml with C.v(0) = 0. At t = 0 the source, the capacitor
# and the diode's curve parameter s are all exactly 0, so the relation s < 0
# (off) starts false and the diode conducts from the first instant; its
# current rises at once (at V*omega/Ron = 3e8 A/s) to follow
# C*V*omega*cos(omega*t) + V*sin(omega*t)/R. The integrator's first step needs
# the consistent derivative of that algebraic current, which initialization
# does not give (it leaves y' = 0 for algebraic unknowns).
#
# Expected (hand calculation as in half_wave_rectifier.yaml, omega = 100*pi,
# R*C = 0.1 s, ideal diode):
# - C.v = source.v = 10*sin(omega*t) from t = 0 to the peak of 10 V at 5 ms
#   (lag Ron*C = 10 ns, drop Ron*i = 30 uV);
# - turn-off at omega*t_off = pi - atan(omega*R*C): t_off = 5.1013 ms, C.v = 9.9949 V;
# - decay 9.9949*exp(-(t - t_off)/0.1) until it meets the sine at
#   t_on = 23.142 ms with C.v = 8.3450 V;
# - so a peak of 10 V and a ripple of 10 - 8.3450 = 1.655 V, as from any start
#   that the source catches up with before its first peak.
model: HalfWaveRectifierFromZero
description: Sine source, ideal diode, RC load; the capacitor starts at 0 V
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources, ElectricalMagnetic.Analog.Ideal]
components:
  source: {type: SineVoltage, V: 10, f: 50}
  D: {type: IdealDiode}
  R: {type: Resistor, R: 100}
  C: {type: Capacitor, C: 1 mF, v: {start: 0, fixed: true}}
  G: {type: Ground}
connections:
  - [source.p, D.p]
  - [D.n, R.p, C.p]
  - [source.n, R.n, C.n, G.p]
experiment: {startTime: 0, stopTime: 30 ms, interval: 20 us, tolerance: 1e-6}
outputs: [source.v, C.v, D.i, D.off]
