# Modelica.Mechanics.Translational.Examples.Friction (MSL 4.0), with MSL's
# names and parameter values: three uses of Coulomb friction with stick/slip.
#  1) stop1, a MassWithStopAndFriction (m = 1 kg, L = 1 m, stops at +-25 m,
#     F_prop = 1 N.s/m, F_Coulomb = 5 N, F_Stribeck = 10 N, fexp = 2 s/m) pushed
#     by sineForce = 25*sin(2*pi*0.25*t) N: plot stop1.f over stop1.v for the
#     Stribeck curve f = 5 + v + 10*exp(-2*|v|) (sign(v) times it).
#  2) the same system built from a Mass (m = 1 kg, L = 1 m) and a
#     SupportFriction whose f_pos table is MSL's
#     Examples.Utilities.GenerateStribeckFrictionTable(F_prop=1, F_Coulomb=5,
#     F_Stribeck=10, fexp=2, v_max=12, nTable=50): 50 rows v = 12*(i-1)/49,
#     f = 5 + v + 10*exp(-2*v), written out below (the netlist has no functions).
#  3) stop2, a MassWithStopAndFriction between stops at +-0.9 m (L = 1 m, so
#     its centre stays in [-0.4, 0.4] m; F_Coulomb = 3 N, F_Stribeck = 5 N)
#     hanging on a spring (c = 500 N/m, s_rel0 = 1 m) from fixed2 at -1.75 m,
#     starting at s = 0 with v = -5 m/s: it hits the left stop inelastically
#     (v := 0) at 0.0606 s, swings on the spring with friction and sticks for
#     good at 1.046 s at s = -0.2475 m, where the spring force (1.24 N) is far
#     below the static friction 1.001*(3 + 5) N.
#
# Expected result (checked by tests/components/mechanics/clutch_test.cpp):
# stop1 and mass stick until the sine force exceeds the static friction
# (stop1: f0_max = 1.001*15 N at t = asin(15.015/25)/(pi/2) = 0.4102 s;
# mass: peak*f_pos(0) = 15 N at 0.4097 s) and then move alike: the table's
# linear interpolation of the Stribeck curve keeps mass.v within a few
# hundredths of a m/s of stop1.v over the 5 s (0.038 m/s at most); both
# turn from forward to backward sliding at 2.442 s and back at 4.442 s
# without sticking (|v| passes v_small = 1e-3 m/s under a force beyond the
# static friction). stop2.s stays within [-0.4, 0.4] m. MSL's reference
# result (MAP-LIB_ReferenceResults) agrees: impact at 0.0605970 s, and at
# 5 s stop1.v = 6.86486 m/s, mass.v = 6.84273 m/s, stop2.s = -0.24752 m.
model: Friction
description: Use of model Stop (MSL Translational.Examples.Friction)
uses: [Mechanics.Translational.Components, Mechanics.Translational.Sources, Blocks.Sources]
components:
  stop1: {type: MassWithStopAndFriction, L: 1, s: {fixed: true}, v: {fixed: true}, smax: 25,
          smin: -25, m: 1, F_prop: 1, F_Coulomb: 5, F_Stribeck: 10, fexp: 2}
  force: {type: Force}
  sineForce: {type: Sine, amplitude: 25, f: 0.25}
  stop2: {type: MassWithStopAndFriction, L: 1, smax: 0.9, smin: -0.9, F_Coulomb: 3, F_Stribeck: 5,
          s: {start: 0, fixed: true}, m: 1, F_prop: 1, fexp: 2, v: {start: -5, fixed: true}}
  spring: {type: Spring, s_rel0: 1, c: 500}
  fixed2: {type: Fixed, s0: -1.75}
  force2: {type: Force}
  mass: {type: Mass, m: 1, L: 1, s: {fixed: true}, v: {fixed: true}}
  supportFriction:
    type: SupportFriction
    f_pos: [[0, 15], [0.24489795918367346, 11.372412286561172], [0.4897959183673469, 9.244439101588995],
          [0.7346938775510204, 8.03535686748911], [0.9795918367346939, 7.389326380065974], [1.2244897959183674, 7.088306657124507],
          [1.469387755102041, 6.998692774429128], [1.7142857142857142, 7.03861812323367], [1.9591836734693877, 7.157918821735533],
          [2.204081632653061, 7.325856879488491], [2.4489795918367347, 7.523597548807137], [2.693877551020408, 7.739599811061987],
          [2.938775510204082, 7.9667918905525665], [3.183673469387755, 8.200840546586416], [3.4285714285714284, 8.439090579720828],
          [3.673469387755102, 8.67991501269308], [3.9183673469387754, 8.922316912854413], [4.163265306122449, 9.165685408295948],
          [4.408163265306122, 9.409646186380305], [4.653061224489796, 9.653969886502638], [4.8979591836734695, 9.898515967623712],
          [5.142857142857143, 10.14319831302038], [5.387755102040816, 10.387964154547149], [5.63265306122449, 10.632781158447262],
          [5.877551020408164, 10.877629512164946], [6.122448979591836, 11.122497075528264], [6.36734693877551, 11.367376409629465],
          [6.612244897959184, 11.612262956267168], [6.857142857142857, 11.857153922396948], [7.1020408163265305, 12.102047596576828],
          [7.346938775510204, 12.346942930118287], [7.591836734693878, 12.591839280435934], [7.836734693877551, 12.836736253784643],
          [8.081632653061224, 13.08163360889653], [8.326530612244898, 13.32653119793435], [8.571428571428571, 13.571428930310622],
          [8.816326530612244, 13.816326750517735], [9.061224489795919, 14.061224624543323], [9.306122448979592, 14.306122531546256],
          [9.551020408163266, 14.551020458756108], [9.795918367346939, 14.795918398347776], [10.040816326530612, 15.04081634552642],
          [10.285714285714286, 15.285714297353994], [10.53061224489796, 15.530612252030208], [10.775510204081632, 15.775510208451927],
          [11.020408163265307, 16.020408165943213], [11.26530612244898, 16.265306124089868], [11.510204081632653, 16.510204082638108],
          [11.755102040816327, 16.75510204143242], [12, 17.000000000377515]]
connections:
  - [spring.flange_b, stop2.flange_a]
  - [sineForce.y, force.f]
  - [spring.flange_a, fixed2.flange]
  - [force.flange, stop1.flange_a]
  - [force2.flange, mass.flange_a]
  - [mass.flange_b, supportFriction.flange_a]
  - [sineForce.y, force2.f]
# MSL's experiment: StopTime, Interval; the tolerance is ours (MSL sets none).
experiment: {startTime: 0, stopTime: 5.0, interval: 0.001, tolerance: 1e-8}
outputs: [stop1.s, stop1.v, stop1.f, stop1.mode, mass.s, mass.v, supportFriction.f,
          supportFriction.mode, stop2.s, stop2.v, stop2.f, stop2.stopped, stop2.mode, spring.f,
          sineForce.y]
