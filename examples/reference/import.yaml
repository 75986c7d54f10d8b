# import: types from another netlist file (docs/netlist-reference.md, "import").
#
# Shows: `import` lists netlist files, relative to this file's folder; their
# `models` (here RCStage of rc_library.yaml) are used like types of this file.
#
# Two RC stages in cascade on a 1 V source (each R = 1 kOhm, C = 1 uF, so
# RC = 1 ms; the second loads the first). With x = t/RC the voltages are
#   s2.C1.v = 1 - exp(-3x/2)*(cosh(sqrt(5)x/2) + (3/sqrt(5))*sinh(sqrt(5)x/2)),
# s1 faster; both tend to 1 V. e.g. s2.C1.v(1 ms) = 0.21335440 V.
model: Import
description: Two RC stages from an imported library file
uses: [ElectricalMagnetic.Analog.Sources, ElectricalMagnetic.Analog.Basic]
import: [rc_library.yaml]
components:
  V: {type: ConstantVoltage, V: 1}
  s1: {type: RCStage}
  s2: {type: RCStage}
  G: {type: Ground}
connections:
  - [V.p, s1.p]
  - [s1.n, s2.p]
  - [V.n, s1.g, s2.g, G.p]
experiment: {startTime: 0, stopTime: 10 ms, interval: 10 us}
outputs: [s1.C1.v, s2.C1.v]
