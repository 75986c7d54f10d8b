# Initial equations (docs/netlist-reference.md, "initial").
#
# Shows: `initial` lists equations that hold only at the start time, in
# Modelica syntax: a value (C.v = 0.5) or a steady state (der(L.i) = 0). With
# the DAE they make a square system, solved by Newton's method at t0. States
# that get no initial condition start from their start values (with a note).
#
# A 1 V source feeds two branches: R1 = 1 kOhm in series with L = 1 H, and
# R2 = 1 kOhm in series with C = 1 uF. Expected result:
#   der(L.i) = 0 at t0 gives L.i = V/R1 = 1 mA, and it stays there;
#   C.v = 1 - 0.5*exp(-t/1 ms) [V];  C.v(1 ms) = 0.81606028 V.
model: InitialEquations
description: Initial values and a steady-state start
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources]
components:
  V: {type: ConstantVoltage, V: 1}
  R1: {type: Resistor, R: 1 kOhm}
  L: {type: Inductor, L: 1}
  R2: {type: Resistor, R: 1 kOhm}
  C: {type: Capacitor, C: 1 uF}
  G: {type: Ground}
connections:
  - [V.p, R1.p, R2.p]
  - [R1.n, L.p]
  - [R2.n, C.p]
  - [V.n, L.n, C.n, G.p]
initial:
  - der(L.i) = 0
  - C.v = 0.5
experiment: {startTime: 0, stopTime: 5 ms, interval: 10 us}
outputs: [L.i, C.v]
