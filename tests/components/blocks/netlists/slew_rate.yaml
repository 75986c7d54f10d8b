# Steps through SlewRateLimiters: a rising step 0 -> 1 at 0.5 s (Rising = 2,
# so y = 2*(t - 0.5) until 1 s) and a falling step 1 -> 0 at 0.5 s
# (Falling = -4, so y = 1 - 4*(t - 0.5) until 0.75 s).
model: SlewRate
uses: [Blocks.Sources, Blocks.Nonlinear]
components:
  up: {type: Step, height: 1, startTime: 0.5}
  down: {type: Step, offset: 1, height: -1, startTime: 0.5}
  rising: {type: SlewRateLimiter, Rising: 2, Td: 1 ms}
  falling: {type: SlewRateLimiter, Rising: 2, Falling: -4, Td: 1 ms}
connections:
  - [up.y, rising.u]
  - [down.y, falling.u]
experiment: {startTime: 0, stopTime: 1.5, interval: 5 ms, tolerance: 1e-8}
outputs: [rising.y, falling.y]
