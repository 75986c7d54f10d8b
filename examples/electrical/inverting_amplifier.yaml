# Inverting amplifier with an IdealizedOpAmpLimited (V0 = 15000, limits
# Vps = +15 V, Vns = -15 V): a 2 V, 50 Hz sine through R1 = 1 kOhm into the
# inverting input, R2 = 10 kOhm from the output back to it, the non-inverting
# input grounded, a 2 kOhm load.
#
# Shows: the op amp's limited characteristic as an ideal curve: the output
# follows the closed-loop gain until it reaches a supply limit, then stays
# there (a clipped sine); entering and leaving a limit are state events
# (curve parameter s = +-1), the equations keep their structure.
#
# Expected result (hand calculation):
#   closed-loop gain G = -V0*R2/(R1 + R2 + V0*R1) = -9.99267 (-R2/R1 = -10 as V0 -> infinity);
#   opAmp.v_out = G*2*sin(2*pi*50*t) while that is within +-15 V, e.g. -6.17581 V at 1 ms;
#   clipped at -15 V (+15 V) while the source is above 15/|G| = 1.50110 V (below -1.50110 V):
#   from 2.7021 ms to 7.2979 ms, 12.7021 ms to 17.2979 ms, ... (4.5958 ms around each peak);
#   the inverting input is a virtual ground in the linear range: v_in = v_out/V0, at most
#   1 mV in magnitude; during clipping v_in = -0.4545 V at the peaks (the feedback no longer
#   holds it). Load current load.i = v_out/2 kOhm, at most 7.5 mA.
model: InvertingAmplifier
description: Inverting amplifier with a limited op amp, clipping a sine
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources, ElectricalMagnetic.Analog.Ideal]
components:
  source: {type: SineVoltage, V: 2, f: 50}
  R1: {type: Resistor, R: 1 kOhm}
  R2: {type: Resistor, R: 10 kOhm}
  load: {type: Resistor, R: 2 kOhm}
  opAmp: {type: IdealizedOpAmpLimited}
  G: {type: Ground}
connections:
  - [source.p, R1.p]
  - [R1.n, R2.p, opAmp.in_n]
  - [R2.n, opAmp.out, load.p]
  - [source.n, opAmp.in_p, load.n, G.p]
experiment: {startTime: 0, stopTime: 40 ms, interval: 0.1 ms, tolerance: 1e-8}
outputs: [source.v, opAmp.v_in, opAmp.v_out, opAmp.s, opAmp.out.i, load.i, R2.i, opAmp.p_s, opAmp.i_s]
