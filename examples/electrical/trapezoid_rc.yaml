# A TrapezoidVoltage charging an RC low-pass (R = 1 kOhm, C = 1 uF, tau = 1 ms):
# V = 10 V, rising 2 ms, width 3 ms, falling 2 ms, period 10 ms, nperiod = 2,
# from startTime = 0.1 ms on.
#
# Shows: a trapezoidal source whose corners are time events (sample() clocks,
# hit exactly, no root finding); nperiod ending the waveform after two periods.
#
# Expected result (hand calculation, each linear piece of the source
# v_s = a + b*s solved exactly: v = a + b*(s - tau) + (v0 - a + b*tau)*exp(-s/tau)):
#   source.v: 0 until 0.1 ms, ramps at 5 V/ms to 10 V at 2.1 ms, holds 10 V to 5.1 ms,
#   falls to 0 V at 7.1 ms; the same from 10.1 ms; 0 V from 20.1 ms on (nperiod = 2).
#   C.v(2.1 ms) = 10 - 5*(1 - exp(-2)) = 5.67668 V (a ramp lags by tau)
#   C.v(5.1 ms) = 10 - 4.32332*exp(-3) = 9.78475 V
#   C.v(7.1 ms) = 4.29419 V, C.v(10.1 ms) = 0.21380 V, C.v(12.1 ms) = 5.70561 V,
#   C.v(15.1 ms) = 9.78619 V, then decaying: C.v(25 ms) = 1.592 mV.
model: TrapezoidRC
description: RC low-pass driven by two periods of a trapezoidal voltage
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources]
components:
  source: {type: TrapezoidVoltage, V: 10, rising: 2 ms, width: 3 ms, falling: 2 ms,
           period: 10 ms, nperiod: 2, startTime: 0.1 ms}
  R: {type: Resistor, R: 1 kOhm}
  C: {type: Capacitor, C: 1 uF, v: {start: 0, fixed: true}}
  G: {type: Ground}
connections:
  - [source.p, R.p]
  - [R.n, C.p]
  - [source.n, C.n, G.p]
experiment: {startTime: 0, stopTime: 30 ms, interval: 0.25 ms, tolerance: 1e-8}
outputs: [source.v, C.v, R.i]
