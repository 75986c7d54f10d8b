# A LimPID (PI) controlling a first-order plant (k = 1, T = 1 s) to a setpoint
# of 0.8 with the actuator limited to [-1, 1]: the output saturates at first,
# anti-windup keeps the integrator bounded, the plant settles at the setpoint.
model: LimPIDLoop
uses: [Blocks.Sources, Blocks.Continuous]
components:
  setpoint: {type: Step, height: 0.8, startTime: 0}
  controller: {type: LimPID, controllerType: 2, k: 5, Ti: 0.5, yMax: 1}
  plant: {type: FirstOrder, k: 1, T: 1}
connections:
  - [setpoint.y, controller.u_s]
  - [plant.y, controller.u_m]
  - [controller.y, plant.u]
experiment: {startTime: 0, stopTime: 10, interval: 10 ms, tolerance: 1e-8}
outputs: [controller.y, controller.y_unlimited, controller.xi, controller.controlError, plant.y]
