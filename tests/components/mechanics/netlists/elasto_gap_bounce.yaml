# A mass slides at 1 m/s onto an ElastoGap (stiff spring, no damping) to the
# housing and bounces back. m = 10 kg, c = 1e4 N/m: contact starts at t = 0.5 s
# and lasts half a period of the contact oscillator, pi*sqrt(m/c) = 0.099345883 s;
# the deepest penetration is v0*sqrt(m/c) = 0.031622777 m; the mass leaves with
# +1 m/s (elastic impact); out of contact the gap exerts no force.
model: ElastoGapBounce
uses: [Mechanics.Translational.Components]
components:
  fixed: {type: Fixed}
  gap: {type: ElastoGap, c: 1e4, d: 0}
  mass: {type: Mass, m: 10}
connections:
  - [fixed.flange, gap.flange_a]
  - [gap.flange_b, mass.flange_a]
initial:
  - mass.s = 0.5
  - mass.v = -1
experiment: {startTime: 0, stopTime: 1.5, interval: 1 ms, tolerance: 1e-8, maxStep: 1 ms}
outputs: [mass.s, mass.v, gap.f]
