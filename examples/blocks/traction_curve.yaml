# A tractive-effort curve as a table over speed (docs/netlist-reference.md, "Tables").
#
# Shows: Blocks.Tables.CombiTable1Ds looking up a state (the train speed):
# no events (as in MSL), its slope enters the Jacobian analytically.
# A 500 t train starts from rest with the effort F(v) of the table: a constant
# 300 kN up to 20 m/s, then falling (constant power) to 61.7 kN at 97.2 m/s.
# Expected: a = F/m = 0.6 m/s^2 at first, so v = 0.6 t and v reaches 20 m/s
# at t = 33.33 s (v(20 s) = 12 m/s); beyond, the speed keeps rising ever slower.
# Checked by tests/e2e/tables_test.cpp.
model: TractionCurve
description: A 500 t train accelerated by a tabulated tractive-effort curve
uses: [Blocks.Tables, Mechanics.Translational.Components, Mechanics.Translational.Sources,
       Mechanics.Translational.Sensors]
parameters:
  m: {value: 500 t, unit: kg, description: train mass}
components:
  train: {type: Mass, m: m, v: {start: 0, fixed: true}, s: {start: 0, fixed: true}}
  speed: {type: SpeedSensor}
  effort:
    type: CombiTable1Ds
    table: [[0, 300e3], [20, 300e3], [40, 150e3], [60, 100e3], [97.2, 61.7e3]]
    extrapolation: HoldLastPoint
  force: {type: Force}
connections:
  - [train.flange_b, speed.flange]
  - [speed.v, effort.u]
  - [effort.y[1], force.f]
  - [force.flange, train.flange_a]
experiment: {stopTime: 120, interval: 1, tolerance: 1e-8}
outputs: [train.v, train.s, effort.y[1]]
