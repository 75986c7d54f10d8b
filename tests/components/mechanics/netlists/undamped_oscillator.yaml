# Undamped mass on a spring: E = m*v^2/2 + c*s_rel^2/2 is conserved.
# m = 2 kg, c = 50 N/m (w0 = 5 rad/s, period 1.2566 s), released from rest at
# 0.2 m: E = 0.5*50*0.04 = 1 J throughout.
model: UndampedOscillator
uses: [Mechanics.Translational.Components]
components:
  fixed: {type: Fixed}
  spring: {type: Spring, c: 50}
  mass: {type: Mass, m: 2}
connections:
  - [fixed.flange, spring.flange_a]
  - [spring.flange_b, mass.flange_a]
initial:
  - mass.s = 0.2
  - mass.v = 0
experiment: {startTime: 0, stopTime: 5, interval: 1 ms, tolerance: 1e-10}
outputs: [mass.s, mass.v, spring.s_rel, spring.f]
