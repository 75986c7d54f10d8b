# A LimPID (PID) controlling a first-order plant (k = 2, T = 1 s), the whole
# loop started in steady state (initType = SteadyState on both): the
# setpoint 0.6 holds the plant at 0.6 with the controller output 0.3, the
# integrator providing it all (xi = 0.3/k = 0.15, no error, xd = wd*u_s - u_m = -0.6).
# A setpoint step at 1 s then moves the loop; before it nothing changes.
# yMax = 2 keeps the limiter unsaturated at the start guess (all zero: the
# unlimited output would be 1.2): without MSL's homotopy the steady-state
# Newton iteration cannot start from a saturated limiter (zero Jacobian).
model: LimPIDSteady
uses: [Blocks.Sources, Blocks.Continuous]
components:
  setpoint: {type: Step, offset: 0.6, height: 0.2, startTime: 1}
  controller: {type: LimPID, k: 2, Ti: 0.5, Td: 0.1, yMax: 2, initType: SteadyState}
  plant: {type: FirstOrder, k: 2, T: 1, initType: SteadyState}
connections:
  - [setpoint.y, controller.u_s]
  - [plant.y, controller.u_m]
  - [controller.y, plant.u]
experiment: {startTime: 0, stopTime: 5, interval: 10 ms, tolerance: 1e-8}
outputs: [controller.y, controller.xi, controller.xd, controller.controlError, plant.y]
