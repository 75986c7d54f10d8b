# A PI controller closing a loop around a first-order plant.
#
#   setpoint (Step) -> error = Feedback(u1 = setpoint, u2 = plant.y)
#                   -> controller (Blocks.Continuous.PI) -> plant (FirstOrder)
#
# Shows: a feedback loop of signal blocks (an algebraic path through the
# controller's proportional part), integral action removing the steady-state
# error.
#
# Expected result: the PI time constant equals the plant's (T = Tp = 0.5 s), so
# the controller zero cancels the plant pole and the open loop is
# k*kp/(T*s); the closed loop is a first-order lag with tau = T/(k*kp) = 1/6 s:
#   plant.y = 1 - exp(-(t - 0.2)/tau)   for t >= 0.2 s (the setpoint step)
# The error tends to 0 (no steady-state error), the PI state x to
# 1/(k*kp) = 1/3 (plant.u = k*x = 0.5 = setpoint/kp).
model: PILoop
description: PI control of a first-order plant, zero steady-state error
uses: [Blocks.Sources, Blocks.Math, Blocks.Continuous]
components:
  setpoint: {type: Step, height: 1, startTime: 0.2}
  error: {type: Feedback}
  controller: {type: PI, k: 1.5, T: 0.5}
  plant: {type: FirstOrder, k: 2, T: 0.5}
connections:
  - [setpoint.y, error.u1]
  - [plant.y, error.u2]
  - [error.y, controller.u]
  - [controller.y, plant.u]
experiment: {startTime: 0, stopTime: 3, interval: 10 ms, tolerance: 1e-8}
outputs: [setpoint.y, error.y, controller.x, controller.y, plant.y]
