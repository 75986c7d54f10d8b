# Integrator of a sine: y = (1 - cos(2*pi*f*t))/(2*pi*f) for f = 2 Hz, k = 1, y_start = 0.
model: IntegratorSine
uses: [Blocks.Sources, Blocks.Continuous]
components:
  sine: {type: Sine, amplitude: 1, f: 2 Hz}
  integrator: {type: Integrator}
connections:
  - [sine.y, integrator.u]
experiment: {startTime: 0, stopTime: 2, interval: 5 ms, tolerance: 1e-8}
outputs: [sine.y, integrator.y]
