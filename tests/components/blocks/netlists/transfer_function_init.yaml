# Blocks.Continuous.TransferFunction with each initType, a constant input
# u = 2 from t = 0 (and a sine for the static one):
#   steady  b = {3, 1}, a = {2, 5, 4}, SteadyState:       y = b[2]/a[3]*u = 0.5 throughout
#   output  b = {1}, a = {1, 3, 2} = 1/((s + 1)*(s + 2)), InitialOutput, y_start = 0.25
#           (and der(x_scaled[2]) = 0, so y'(0) = 0):     y = 1 - 1.5*exp(-t) + 0.75*exp(-2*t)
#   state   the same with InitialState, x_start = {0.5, 0.1}: x[2] = y(0) = 0.1 and
#           x[1] = y'(0) = 0.5 (the canonical form's y = x[2]): y = 1 - 1.3*exp(-t) + 0.4*exp(-2*t)
#   static  b = {3}, a = {2}: no state, y = d*u = 1.5*sin(2*pi*t)
#   integ   b = {1}, a = {1, 0} = 1/s (a_end = 1: a[end] is zero): y = 2*t
model: TransferFunctionInit
uses: [Blocks.Sources, Blocks.Continuous]
components:
  u: {type: Constant, k: 2}
  sine: {type: Sine, amplitude: 1, f: 1 Hz}
  steady: {type: TransferFunction, b: [3, 1], a: [2, 5, 4], initType: SteadyState}
  output: {type: TransferFunction, b: [1], a: [1, 3, 2], initType: InitialOutput, y_start: 0.25}
  state: {type: TransferFunction, b: [1], a: [1, 3, 2], initType: InitialState, x_start: [0.5, 0.1]}
  static: {type: TransferFunction, b: [3], a: [2]}
  integ: {type: TransferFunction, b: [1], a: [1, 0]}
connections:
  - [u.y, steady.u, output.u, state.u, integ.u]
  - [sine.y, static.u]
experiment: {startTime: 0, stopTime: 3, interval: 10 ms, tolerance: 1e-9}
outputs: [steady.y, output.y, state.y, state.x[*], static.y, integ.y]
