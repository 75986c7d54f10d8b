# A PI speed controller holding an inertia's speed against a load step
# (Blocks.Continuous.LimPID driving Mechanics.Rotational).
#
# Shows: a controller from Blocks acting on a mechanical model through a
# Torque source and a SpeedSensor; the limited output (yMax) with
# anti-windup; integral action rejecting a load.
#
# J = 0.5 kg.m2 starts at rest; the setpoint is 100 rad/s and the drive torque
# is limited to 20 N.m, so the inertia first accelerates at 20/0.5 = 40 rad/s^2
# (w = 40 t while saturated: 40 rad/s at 1 s). A load of 10 N.m acts from 5 s
# on; the integrator takes it over: from about 8 s w = 100 rad/s again and the
# drive torque is 10 N.m. Checked by tests/e2e/mechanics_examples_test.cpp.
model: PidSpeedControl
description: A limited PI controller holding an inertia's speed against a load step
uses: [Blocks.Sources, Blocks.Continuous, Mechanics.Rotational.Components,
       Mechanics.Rotational.Sources, Mechanics.Rotational.Sensors]
components:
  setpoint: {type: Constant, k: 100}
  controller: {type: LimPID, controllerType: 2, k: 2, Ti: 0.2, yMax: 20}
  drive: {type: Torque}
  inertia: {type: Inertia, J: 0.5, w: {start: 0, fixed: true}, phi: {start: 0, fixed: true}}
  speed: {type: SpeedSensor}
  load_profile: {type: Step, height: -10, startTime: 5}
  load: {type: Torque}
connections:
  - [setpoint.y, controller.u_s]
  - [speed.w, controller.u_m]
  - [controller.y, drive.tau]
  - [drive.flange, inertia.flange_a]
  - [inertia.flange_b, speed.flange, load.flange]
  - [load_profile.y, load.tau]
experiment: {stopTime: 10, interval: 10 ms, tolerance: 1e-8}
outputs: [inertia.w, controller.y, load.tau]
