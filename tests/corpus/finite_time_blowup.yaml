# Solver failure: der(x) = x^2 with x(0) = 1 has the solution x = 1/(1 - t),
# which blows up at t = 1, inside the run (stopTime 2). The run stops with
# exit 3, the result holds the rows up to about t = 1, and the message names
# the time and the variable x (checked by SolverFailure in corpus_test.cpp).
# expect-exit: 3
# expect-line: none
model: FiniteTimeBlowup
variables:
  x: {start: 1, fixed: true}
equations:
  - der(x) = x^2
experiment: {startTime: 0, stopTime: 2, interval: 0.01, tolerance: 1e-6}
outputs: [x]
