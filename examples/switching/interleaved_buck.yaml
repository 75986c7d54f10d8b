# Three-leg interleaved buck converter: one InterleavedPWM (n = 3, 10 kHz,
# duty cycle D = 0.3) fires three half bridges (ElectricalMagnetic.PowerElectronics.HalfBridge)
# from a 100 V source; each leg's inductor L = 1 mH feeds the same capacitor
# C = 20 uF and load R = 5 Ohm. The legs' carriers are shifted by a third of
# a period, so their current ripples partly cancel in the capacitor.
#
# Shows: vector-sized connectors (pwm.fire[1..3]) addressed by index, the
# carrier sample() events of three phase-shifted legs, a multi-phase converter.
#
# Expected (continuous conduction, Ron = 1e-5 Ohm: ideal within 1e-4):
#   average output   C.v = D*Vin = 30 V, load current 6 A, 2 A per leg;
#   leg ripple       dI = (Vin - Vout)*D/(f*L) = 70*0.3/(1e4*1e-3) = 2.1 A peak to peak;
#   capacitor        the legs' sum ripples at 3*f: with D < 1/3 one leg at a time is on, so
#                    the sum rises at (Vin - 3*Vout)/L for D/f and d(sum) = 10/1e-3*0.3e-4 = 0.3 A,
#                    C.v ripple = 0.3/(8*3*f*C) = 0.0625 V,
#   against 2.1/(8*f*C) = 1.31 V for a single leg with the same L and C
#   (tests/components/switching/netlists/single_leg_buck.yaml).
# Without resistance in the legs nothing shares the current between them: each
# leg keeps the average its start gives it. The initial equations start each
# at its steady-state value for its carrier phase (leg k at the phase
# 1 - (k - 1)/3 of its period, the current rising 7e4 A/s while on, falling
# 3e4 A/s while off), so every leg averages 2 A: leg 1 at turn-on 2 - 1.05 =
# 0.95 A, leg 2 (phase 2/3) 3.05 - 3e4*(2/3 - 0.3)/f = 1.95 A, leg 3 (phase
# 1/3) 2.95 A. The remaining L-C transient decays as exp(-5000*t).
model: InterleavedBuck
description: Three-leg interleaved buck converter, 100 V to 30 V
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources, ElectricalMagnetic.PowerElectronics,
       ElectricalMagnetic.PowerElectronics.Control]
components:
  Vin: {type: ConstantVoltage, V: 100}
  pwm: {type: InterleavedPWM, n: 3, f: 10 kHz, constantDutyCycle: 0.3}
  leg: {type: HalfBridge, count: 3}
  L: {type: Inductor, L: 1 mH, count: 3}
  C: {type: Capacitor, C: 20 uF, v: {start: 30, fixed: true}}
  R: {type: Resistor, R: 5}
  G: {type: Ground}
connections:
  - {for: "k in 1:3", connect: [pwm.fire[k], leg[k].fire]}
  - {for: "k in 1:3", connect: [Vin.p, leg[k].dc_p]}
  - {for: "k in 1:3", connect: [Vin.n, leg[k].dc_n]}
  - {for: "k in 1:3", connect: [leg[k].ac, L[k].p]}
  - {for: "k in 1:3", connect: [L[k].n, C.p]}
  - [C.p, R.p]
  - [Vin.n, C.n, R.n, G.p]
initial:
  - L[1].i = 0.95
  - L[2].i = 1.95
  - L[3].i = 2.95
experiment: {startTime: 0, stopTime: 6 ms, interval: 1 us, tolerance: 1e-7}
outputs: [C.v, L[*].i, pwm.fire[*]]
