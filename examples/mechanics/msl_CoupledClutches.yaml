# Modelica.Mechanics.Rotational.Examples.CoupledClutches (MSL 4.0), with
# MSL's names and parameter values: a drive train of four inertias J1..J4
# (1 kg.m2 each) joined by three clutches (peak = 1.1, fn_max = 20 N, MSL's
# default mu_pos = [0, 0.5] and cgeo = 1: a sliding torque of 10*f_normalized N.m).
# J1 starts at 10 rad/s, the others at rest; J1 is driven by the torque
# sin1 = 10*sin(2*pi*5*t) N.m, which reacts on the fixed housing.
#
# Shows: a variable-structure drive train (2^3 configurations) switched by
# the clutch inputs: clutch1 gets sin2 = cos(2*pi*f*t) (f = 0.2 Hz: engaged
# from t = 0, released when the cosine reaches 0 at t = 1.25 s), clutch2 the
# step step1 at T2 = 0.4 s and clutch3 the step step2 at T3 = 0.9 s.
# Plot J1.w .. J4.w, clutchX.tau and clutchX.mode (-1 backward sliding,
# 0 stuck, 1 forward sliding, 2 free).
#
# Expected result (checked by tests/components/mechanics/clutch_test.cpp,
# also against an independent fixed-step simulation of the clutch logic):
# clutch2 is free (mode 2) until 0.4 s and clutch3 until 0.9 s, clutch1 from
# 1.25 s; a sliding clutch transmits 10*f_normalized N.m against its slip,
# a locked one at most 1.1 times that, and the inertias it joins turn at one
# speed. clutch2 locks at 0.7096 s (J2 and J3 at 3.096 rad/s) and stays
# locked; clutch1 locks at 0.7917 s, slips again at 0.8311 s (the sine drive
# exceeds its grip), locks at 0.9069 s and slips from 1.0003 s; clutch3
# locks at 1.1440 s (J2 = J3 = J4 = 2.440 rad/s). From 1.25 s J1 turns alone
# and J2..J4 coast together at 2.4632 rad/s; J1.w(1.5 s) = 3.2471 rad/s.
# The clutch torques are internal, so the angular momentum is
#   J1.w + J2.w + J3.w + J4.w = 10 + (1 - cos(10*pi*t))/pi   at every t
# (10 + 2/pi = 10.6366 N.m.s at t = 1.5 s). MSL's reference result
# (MAP-LIB_ReferenceResults) agrees to 5e-5 rad/s (J1.w(1.5 s) = 3.247035).
model: CoupledClutches
description: Drive train with 3 dynamically coupled clutches (MSL Rotational.Examples.CoupledClutches)
uses: [Mechanics.Rotational.Components, Mechanics.Rotational.Sources, Blocks.Sources]
parameters:
  f: {value: 0.2, unit: Hz, description: Frequency of sine function to invoke clutch1}
  T2: {value: 0.4, unit: s, description: Time when clutch2 is invoked}
  T3: {value: 0.9, unit: s, description: Time when clutch3 is invoked}
components:
  J1: {type: Inertia, J: 1, phi: {fixed: true, start: 0}, w: {start: 10, fixed: true}}
  torque: {type: Torque, useSupport: true}
  clutch1: {type: Clutch, peak: 1.1, fn_max: 20}
  sin1: {type: Sine, amplitude: 10, f: 5}
  step1: {type: Step, startTime: T2}
  J2: {type: Inertia, J: 1, phi: {fixed: true, start: 0}, w: {fixed: true, start: 0}}
  clutch2: {type: Clutch, peak: 1.1, fn_max: 20}
  J3: {type: Inertia, J: 1, phi: {fixed: true, start: 0}, w: {fixed: true, start: 0}}
  clutch3: {type: Clutch, peak: 1.1, fn_max: 20}
  J4: {type: Inertia, J: 1, phi: {fixed: true, start: 0}, w: {fixed: true, start: 0}}
  sin2: {type: Sine, amplitude: 1, f: f, phase: 1.570796326794897}
  step2: {type: Step, startTime: T3}
  fixed: {type: Fixed}
connections:
  - [torque.flange, J1.flange_a]
  - [J1.flange_b, clutch1.flange_a]
  - [clutch1.flange_b, J2.flange_a]
  - [J2.flange_b, clutch2.flange_a]
  - [clutch2.flange_b, J3.flange_a]
  - [J3.flange_b, clutch3.flange_a]
  - [clutch3.flange_b, J4.flange_a]
  - [sin1.y, torque.tau]
  - [sin2.y, clutch1.f_normalized]
  - [step1.y, clutch2.f_normalized]
  - [step2.y, clutch3.f_normalized]
  - [fixed.flange, torque.support]
# MSL's experiment: StopTime, Interval; the tolerance is ours (MSL sets none).
experiment: {startTime: 0, stopTime: 1.5, interval: 0.001, tolerance: 1e-8}
outputs: [J1.w, J2.w, J3.w, J4.w, J1.phi, J4.phi, clutch1.tau, clutch2.tau, clutch3.tau,
          clutch1.mode, clutch2.mode, clutch3.mode, clutch1.locked, clutch2.locked,
          clutch3.locked, clutch1.w_rel, clutch2.w_rel, clutch3.w_rel, clutch1.f_normalized,
          clutch2.f_normalized, clutch3.f_normalized,
          clutch1.tau0_max, clutch2.tau0_max, clutch3.tau0_max, sin1.y, torque.support.tau,
          clutch1.phi_rel, clutch2.phi_rel, clutch3.phi_rel]
