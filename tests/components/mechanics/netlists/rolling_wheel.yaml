# A constant torque turns a wheel (inertia J) that rolls a mass m along.
# tau = 3 N.m, J = 0.5 kg.m2, radius = 0.3 m, m = 10 kg: the inertia seen by
# the torque is J + m*radius^2 = 1.4 kg.m2, so wheel.a = 3/1.4 rad/s2,
# mass.a = radius*wheel.a, mass.s = radius*wheel.phi, and the rolling contact
# pushes the mass with m*mass.a = 6.4285714 N.
model: RollingWheel
uses: [Mechanics.Rotational.Components, Mechanics.Rotational.Sources, Mechanics.Translational.Components]
components:
  drive: {type: ConstantTorque, tau_constant: 3}
  wheel: {type: Inertia, J: 0.5}
  contact: {type: IdealRollingWheel, radius: 0.3}
  mass: {type: Mass, m: 10}
connections:
  - [drive.flange, wheel.flange_a]
  - [wheel.flange_b, contact.flangeR]
  - [contact.flangeT, mass.flange_a]
initial:
  - wheel.phi = 0
  - wheel.w = 0
experiment: {startTime: 0, stopTime: 2, interval: 10 ms, tolerance: 1e-8}
outputs: [wheel.phi, wheel.w, mass.s, mass.v, mass.a, contact.flangeT.f]
