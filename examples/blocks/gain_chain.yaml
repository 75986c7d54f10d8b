# Signal blocks: a sine source feeds a gain, and a model-level variable z
# integrates the gain's output.
#
# Shows: signal connections (an output drives an input), a block's output used
# by name in a model-level equation, `variables` with a fixed start.
#
# Expected result (amplitude 1, f = 1 Hz, k = 2, z(0) = 0):
#   s.y = sin(2*pi*t);  g.y = 2*sin(2*pi*t)
#   z   = (1 - cos(2*pi*t))/pi
# e.g. z(0.25) = 0.31830989, z(0.5) = 0.63661977 (its maximum), z(1) = 0.
model: GainChain
description: Sine through a gain, integrated
uses: [Blocks.Sources, Blocks.Math]
components:
  s: {type: Sine, amplitude: 1, f: 1 Hz}
  g: {type: Gain, k: 2}
connections:
  - [s.y, g.u]
variables:
  z: {start: 0, fixed: true}
equations:
  - der(z) = g.y
experiment: {startTime: 0, stopTime: 2, interval: 10 ms, tolerance: 1e-8}
outputs: [s.y, g.y, z]
