# A ramp from -3 to 3 over 6 s through a Limiter (uMax 1, uMin -1) and a
# DeadZone (uMax 1, uMin -0.5): y = clamp(u) and the dead-zone map on every
# row. The integral of the ramp, -3*t + t^2/2, gives the model a state (the
# engine's event handling locates the limits' kinks only in models with states).
model: StaticMaps
uses: [Blocks.Sources, Blocks.Nonlinear, Blocks.Continuous]
components:
  ramp: {type: Ramp, height: 6, duration: 6, offset: -3}
  limiter: {type: Limiter, uMax: 1}
  deadZone: {type: DeadZone, uMax: 1, uMin: -0.5}
  area: {type: Integrator}
connections:
  - [ramp.y, limiter.u, deadZone.u, area.u]
experiment: {startTime: 0, stopTime: 6, interval: 10 ms, tolerance: 1e-8}
outputs: [ramp.y, limiter.y, deadZone.y, area.y]
