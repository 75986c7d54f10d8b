# Boost converter: a 20 V source feeding an inductor into the switch node; an
# ideal closing switch from the switch node to ground, driven by a 10 kHz PWM
# with duty cycle D = 0.5; an ideal diode from the switch node to the output
# capacitor and the load. The PWM carrier restarts at sample() time events; the
# switch opens at the state event D = sawtooth; the diode commutates at the
# state events of its curve parameter.
#
# Expected (continuous conduction, ideal elements):
#   average output  C.v = Vin/(1-D) = 40 V, load current 40/20 = 2 A,
#                   inductor (input) current Vout*Iout/Vin = 4 A;
#   inductor ripple dI = Vin*D/(f*L) = 20*0.5/(1e4*1e-3) = 1 A
#                   (peak to peak; dI/2 = 0.5 A < 4 A: continuous conduction);
#   output ripple   dV = Iout*D/(f*C) = 2*0.5/(1e4*20e-6) = 5 V.
# Averaged dynamics: omega0 = (1-D)/sqrt(L*C) = 3536 rad/s, decay 1/(2*R*C) =
# 1250 1/s. The start values are those of the periodic state at the start of a
# period (switch closing: L.i at its minimum 3.5 A, C.v near its maximum), so
# the start-up transient is small and has died out after 4 ms.
model: BoostConverter
description: PWM boost converter, 20 V to 40 V
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources, ElectricalMagnetic.Analog.Ideal,
       ElectricalMagnetic.PowerElectronics, ElectricalMagnetic.PowerElectronics.Control, Blocks.Sources]
components:
  Vin: {type: ConstantVoltage, V: 20}
  duty: {type: Constant, k: 0.5}
  pwm: {type: SignalPWM, f: 10 kHz}
  S: {type: IdealClosingSwitch}
  D: {type: IdealDiode}
  L: {type: Inductor, L: 1 mH, i: {start: 3.5, fixed: true}}
  C: {type: Capacitor, C: 20 uF, v: {start: 42.5, fixed: true}}
  R: {type: Resistor, R: 20}
  G: {type: Ground}
connections:
  - [duty.y, pwm.dutyCycle]
  - [pwm.fire, S.control]
  - [Vin.p, L.p]
  - [L.n, S.p, D.p]
  - [D.n, C.p, R.p]
  - [Vin.n, S.n, C.n, R.n, G.p]
experiment: {startTime: 0, stopTime: 10 ms, interval: 1 us, tolerance: 1e-7}
outputs: [C.v, L.i, pwm.fire, D.off]
