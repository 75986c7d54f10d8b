# A trapezoidal signal analysed over each 20 ms period: Blocks.Sources.Trapezoid
# (amplitude 2, rising 2 ms, width 6 ms, falling 2 ms, period 20 ms, from
# startTime = 0.05 ms on) into Blocks.Math.Mean, RootMeanSquare and Harmonic
# (k = 1 and k = 3), all with f = 50 Hz.
#
# Shows: the trapezoid's corners as time events, and the period blocks: an
# integrator reset by sample(1/f, 1/f) with reinit, the output discrete,
# updated at the end of each period (0 during the first, as in MSL).
#
# Expected result from 20 ms on (hand calculation, T = 20 ms, A = 2):
#   mean.y = A*(rising/2 + width + falling/2)/T = 0.8
#   rms.y  = sqrt(A^2*(rising/3 + width + falling/3)/T) = 1.21106
#   the trapezoid, centred at t_c = 5.05 ms, is a rectangle of 8 ms convolved with one of 2 ms:
#   harmonic n has the amplitude a_n = 2*A*(8/20)*sinc(n*8/20)*sinc(n*2/20), sinc(x) = sin(pi*x)/(pi*x),
#   and MSL's angle y_arg = n*2*pi*50*t_c (the harmonic is sqrt(2)*y_rms*cos(n*w*t - y_arg)):
#   first.y_rms = a_1/sqrt(2) = 0.842236, first.y_arg = 1.586504 rad
#   third.y_rms = |a_3|/sqrt(2) = 0.151419, third.y_arg = 3*w*t_c - 2*pi + pi = 1.617920 rad
#     (a_3 = -0.214138 < 0 adds pi)
model: TrapezoidAnalysis
description: Mean, RMS and harmonics of a trapezoidal signal
uses: [Blocks.Sources, Blocks.Math]
components:
  trapezoid: {type: Trapezoid, amplitude: 2, rising: 2 ms, width: 6 ms, falling: 2 ms,
              period: 20 ms, startTime: 0.05 ms}
  mean: {type: Mean, f: 50}
  rms: {type: RootMeanSquare, f: 50}
  first: {type: Harmonic, f: 50, k: 1}
  third: {type: Harmonic, f: 50, k: 3}
connections:
  - [trapezoid.y, mean.u, rms.u, first.u, third.u]
experiment: {startTime: 0, stopTime: 100 ms, interval: 0.7 ms, tolerance: 1e-10}
outputs: [trapezoid.y, mean.y, rms.y, first.y_rms, first.y_arg, third.y_rms, third.y_arg]
