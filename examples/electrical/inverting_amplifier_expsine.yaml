# Two small circuits built from MSL 4.0 Analog parts with MSL's names (not an
# MSL example model; in the spirit of Analog.Examples.OpAmps.InvertingAmplifier).
#
# 1. An inverting amplifier with the ideal op amp (IdealOpAmp3Pin, a
#    nullator-norator pair) driven by an exponentially damped sine
#    (ExpSineVoltage: V = 1 V, f = 50 Hz, damping = 10 1/s): R1 = 1 kOhm from
#    the source to the inverting input, R2 = 4.7 kOhm from the output back to
#    it, the non-inverting input grounded. The output drives the control port
#    of a VCC (transConductance = 2 mS), whose output port feeds a 1 kOhm load.
# 2. A SawToothVoltage (V = 3 V, period = 10 ms) across the primary of a
#    Transformer (L1 = 10 mH, L2 = 40 mH, M = 16 mH) with its secondary open.
#
# Shows: ExpSineVoltage, IdealOpAmp3Pin, VCC, SawToothVoltage (its drops are
# time events), Transformer.
#
# Expected result (hand calculation):
#   source.v = exp(-10*t)*sin(2*pi*50*t);
#   opAmp.out.v = -R2/R1*source.v = -4.7*source.v (e.g. -4.70 V at 5 ms times
#   exp(-0.05) = -4.4708 V), the inverting input a virtual ground (0 V), R1.i = source.v/R1;
#   the VCC draws no current from the op amp output and drives
#   load.i = 2 mS*opAmp.out.v, so load.v = 1 kOhm*load.i = -9.4*source.v;
#   trafo.v2 = M/L1*trafo.v1 = 1.6*trafo.v1 (open secondary, i2 = 0);
#   trafo.i1 = integral of v1/L1: 1.5*k + 15000*T^2 A at T seconds into period k
#   (1.5 A at 10 ms, 1.875 A at 15 ms, 4.5 A at 30 ms, 5.235 A at 37 ms).
model: InvertingAmplifierExpSine
description: Ideal op amp inverting amplifier on a damped sine, VCC stage, saw tooth on a transformer
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources, ElectricalMagnetic.Analog.Ideal]
components:
  source: {type: ExpSineVoltage, V: 1, f: 50, damping: 10}
  R1: {type: Resistor, R: 1 kOhm}
  R2: {type: Resistor, R: 4.7 kOhm}
  opAmp: {type: IdealOpAmp3Pin}
  vcc: {type: VCC, transConductance: 2 mS}
  load: {type: Resistor, R: 1 kOhm}
  sawTooth: {type: SawToothVoltage, V: 3, period: 10 ms}
  trafo: {type: Transformer, L1: 10 mH, L2: 40 mH, M: 16 mH}
  G: {type: Ground}
connections:
  - [source.p, R1.p]
  - [R1.n, R2.p, opAmp.in_n]
  - [R2.n, opAmp.out, vcc.p1]
  - [vcc.n2, load.p]
  - [source.n, opAmp.in_p, vcc.n1, vcc.p2, load.n, G.p]
  - [sawTooth.p, trafo.p1]
  - [sawTooth.n, trafo.n1, trafo.n2, G.p]
initial:
  - trafo.i1 = 0
experiment: {startTime: 0, stopTime: 40 ms, interval: 0.1 ms, tolerance: 1e-8}
outputs: [source.v, opAmp.in_n.v, opAmp.out.v, R1.i, vcc.i2, load.i, load.v, sawTooth.v, trafo.v1,
          trafo.v2, trafo.i1, trafo.i2]
