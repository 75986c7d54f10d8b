# A PI loop around a first-order plant that starts in equilibrium: both
# blocks have initType = SteadyState (Modelica.Blocks.Types.Init), so the
# initial equations der(controller.x) = 0 and der(plant.y) = 0 replace start
# values, and nothing moves until the setpoint steps from 1 to 1.5 at t = 1 s.
# A second plant, alone, starts from its output with initType = InitialOutput.
#
# Shows: enumeration parameters given by their literal (`initType: SteadyState`),
# initial equations contributed by library blocks, an initialization solved
# through the loop (a linear initial system of the whole model).
#
# Expected result. Steady state of the PI (der(x) = e/T = 0) needs e = 0, so
# plant.y = setpoint = 1; the plant's steady state k_p*u = y gives
# controller.y = 1/k_p = 0.5, so controller.x = controller.y/k - e = 1/3.
# These hold from t = 0 to 1 s. The PI time constant equals the plant's
# (0.5 s), so after the step the closed loop is a first-order lag with
# tau = T/(k*k_p) = 1/6 s:
#   plant.y = 1 + 0.5*(1 - exp(-(t - 1)/tau))   for t >= 1 s
# and controller.x tends to 1.5/(k*k_p) = 0.5.
#   lone.y  = 3 - (3 - 0.5)*exp(-t/0.25)  (k*u = 3 with u = 1, y(0) = y_start = 0.5)
model: SteadyStateStart
description: A PI loop initialized in steady state, and a lag started from its output
uses: [Blocks.Sources, Blocks.Math, Blocks.Continuous]
components:
  setpoint: {type: Step, offset: 1, height: 0.5, startTime: 1}
  error: {type: Feedback}
  controller: {type: PI, k: 1.5, T: 0.5, initType: SteadyState}
  plant: {type: FirstOrder, k: 2, T: 0.5, initType: SteadyState}
  one: {type: Constant, k: 1}
  lone: {type: FirstOrder, k: 3, T: 0.25, initType: InitialOutput, y_start: 0.5}
connections:
  - [setpoint.y, error.u1]
  - [plant.y, error.u2]
  - [error.y, controller.u]
  - [controller.y, plant.u]
  - [one.y, lone.u]
experiment: {startTime: 0, stopTime: 3, interval: 10 ms, tolerance: 1e-8}
outputs: [setpoint.y, plant.y, controller.y, controller.x, error.y, lone.y]
