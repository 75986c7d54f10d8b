# Vectors, matrices, tables and enumerations (docs/netlist-reference.md,
# "Vectors, matrices and tables").
#
# Shows: a top-level vector parameter (`weights: [2, -1]`) and its elements
# in an equation (`weights[1]`); a top-level matrix (`steps`) handed to a
# component by name (`table: steps`); a matrix written inline as a list of
# rows (the CombiTable2Ds grid: first row u2 = 0, 1; first column u1 = 0, 2);
# enumerations by their literal (`smoothness: ConstantSegments`,
# `extrapolation: HoldLastPoint`).
#
# Expected: stairs.y[1] = 10 below u = 1, 20 up to 2, 30 from 2 on; the grid
# holds z = 10*u1 + 10*u2, so map.y = 10*u1 + 5; z = 2*stairs - map:
# 10 at t = 0.5 s, 20 at 1.5 s, 30 at 2.5 s.
model: ArraysAndTables
description: Vector and matrix parameters, tables and enumeration literals
uses: [Blocks.Tables, Blocks.Sources]
parameters:
  weights: [2, -1]
  steps: [[0, 10], [1, 20], [2, 30]]
components:
  ramp: {type: Ramp, height: 3, duration: 3}
  stairs: {type: CombiTable1Ds, table: steps, smoothness: ConstantSegments, extrapolation: HoldLastPoint}
  map: {type: CombiTable2Ds, table: [[0, 0, 1], [0, 0, 10], [2, 20, 30]]}
  half: {type: Constant, k: 0.5}
variables:
  z: {}
equations:
  - z = weights[1]*stairs.y[1] + weights[2]*map.y
connections:
  - [ramp.y, stairs.u, map.u1]
  - [half.y, map.u2]
experiment: {stopTime: 3, interval: 0.5}
outputs: [stairs.y[1], map.y, z]
