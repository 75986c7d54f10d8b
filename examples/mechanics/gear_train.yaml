# A constant motor torque accelerates a small inertia that drives a large one
# through an ideal 5:1 reduction gear.
#
# Shows: Mechanics.Rotational.Components.IdealGear. Its constraint
# motor.phi = ratio*load.phi ties two inertias, so the model has index 2: one
# of the two (phi, w) pairs becomes dummy states after index reduction.
#
# Expected result. With tau = 10 N.m, J1 = 0.01 kg.m2, J2 = 1 kg.m2, ratio = 5,
# from rest: the inertia seen by the motor is J1 + J2/ratio^2 = 0.05 kg.m2, so
#   motor.a = tau/(J1 + J2/ratio^2) = 200 rad/s2,  load.a = motor.a/ratio = 40 rad/s2
#   motor.w(t) = 200*t, load.w(t) = 40*t, motor.phi = 100*t^2 = ratio*load.phi
#   torque into the load: torqueSensor.tau = J2*load.a = 40 N.m = ratio*(tau - J1*motor.a)
# e.g. at t = 1 s: motor.w = 200 rad/s, load.w = 40 rad/s, load.phi = 20 rad.
model: GearTrain
description: Two inertias through an ideal gear, driven by a constant torque
uses: [Mechanics.Rotational.Components, Mechanics.Rotational.Sources, Mechanics.Rotational.Sensors]
parameters:
  tau0: {value: 10 N.m, description: motor torque}
  ratio0: {value: 5, description: gear ratio (motor angle / load angle)}
components:
  drive: {type: ConstantTorque, tau_constant: tau0}
  motor: {type: Inertia, J: 0.01}
  gear: {type: IdealGear, ratio: ratio0}
  torqueSensor: {type: TorqueSensor}
  load: {type: Inertia, J: 1}
connections:
  - [drive.flange, motor.flange_a]
  - [motor.flange_b, gear.flange_a]
  - [gear.flange_b, torqueSensor.flange_a]
  - [torqueSensor.flange_b, load.flange_a]
initial:
  - motor.phi = 0
  - motor.w = 0
experiment: {startTime: 0, stopTime: 1, interval: 1 ms, tolerance: 1e-8}
outputs: [motor.phi, motor.w, motor.a, load.phi, load.w, load.a, torqueSensor.tau]
