# Stick-slip: a spring pulled at constant speed drags a block over a floor
# with Stribeck friction (Mechanics.Translational.Components.MassWithStopAndFriction,
# MSL's default friction: F_Coulomb = 5 N, F_Stribeck = 10 N, F_prop = 1 N.s/m,
# fexp = 2 s/m). The block sticks (v = 0, a = 0, the friction force takes the
# spring force) until the spring force reaches the static friction
# f0_max = 1.001*(F_Coulomb + F_Stribeck) = 15.015 N, slips forward while the
# friction drops along the Stribeck curve, sticks again when v returns to 0,
# and the cycle repeats. Every change of mode is a state event.
#
# Expected: first breakaway at t = f0_max/(c*v_belt) = 15.015/(100*0.1) = 1.5015 s;
# each slip ends with the spring force at about 1.44 N; the next breakaway
# follows (15.015 - 1.44)/10 = 1.358 s later; a cycle takes about 1.805 s
# (breakaways at 1.5015, 3.3069, 5.1122, ... s), with a handful of events per
# cycle (the changes of mode and the relations on v and sa crossing their
# thresholds), a few tens in 10 s.
model: StickSlip
description: A block dragged through a spring over a floor with Stribeck friction
uses: [Mechanics.Translational.Components, Mechanics.Translational.Sources, Blocks.Sources]
parameters:
  v_belt: {value: 0.1, unit: m/s, description: speed of the pulling end}
components:
  belt: {type: Ramp, height: 10*v_belt, duration: 10}
  drive: {type: Position, exact: true}
  spring: {type: Spring, c: 100}
  block: {type: MassWithStopAndFriction, m: 1}
connections:
  - [belt.y, drive.s_ref]
  - [drive.flange, spring.flange_a]
  - [spring.flange_b, block.flange_a]
initial:
  - block.s = 0
  - block.v = 0
experiment: {startTime: 0, stopTime: 10, interval: 10 ms, tolerance: 1e-8}
outputs: [block.s, block.v, block.a, block.f, block.mode, block.locked, spring.f]
