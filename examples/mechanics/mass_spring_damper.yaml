# A sliding mass on a spring-damper to the housing, released from rest 10 cm
# from its equilibrium: an underdamped free oscillation.
#
# Shows: Mechanics.Translational components; SpringDamper's relative states
# (s_rel, v_rel, preferred) and the Mass's absolute ones (s, v) are tied by
# s_rel = mass.s - fixed.s0, so two of the four are dummy states.
#
# Expected result. With m = 1 kg, c = 100 N/m, d = 2 N.s/m:
#   alpha = d/(2*m) = 1 1/s, w0 = sqrt(c/m) = 10 rad/s, damping ratio 0.1,
#   wd = sqrt(w0^2 - alpha^2) = 9.9498744 rad/s (period 0.63148388 s),
#   mass.s(t) = x0*exp(-alpha*t)*(cos(wd*t) + alpha/wd*sin(wd*t))     [m], x0 = 0.1 m
#   mass.v(t) = -x0*w0^2/wd*exp(-alpha*t)*sin(wd*t)                    [m/s]
# e.g. first minimum at t = pi/wd = 0.31574194 s with mass.s = -0.072924761 m;
# mass.s(0.5) = 0.0098550668, mass.s(1) = -0.033685168, mass.s(2) = 0.0079116024;
# mass.v(1) = 0.18534571.
model: MassSpringDamper
description: Free oscillation of a mass on a spring-damper
uses: [Mechanics.Translational.Components]
parameters:
  m0: {value: 1 kg, description: mass}
  c0: {value: 100 N/m, description: spring constant}
  d0: {value: 2 N.s/m, description: damping constant}
  x0: {value: 0.1 m, description: initial displacement}
components:
  fixed: {type: Fixed}
  springDamper: {type: SpringDamper, c: c0, d: d0}
  mass: {type: Mass, m: m0}
connections:
  - [fixed.flange, springDamper.flange_a]
  - [springDamper.flange_b, mass.flange_a]
initial:
  - mass.s = x0
  - mass.v = 0
experiment: {startTime: 0, stopTime: 5, interval: 1 ms, tolerance: 1e-8}
outputs: [mass.s, mass.v, springDamper.f]
