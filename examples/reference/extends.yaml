# extends: a user-defined component with no C++ (docs/netlist-reference.md, "extends").
#
# Shows: a sub-model that extends a library type inherits its connectors,
# parameters, variables and equations, and adds its own. Here LeakyCapacitor
# extends ElectricalMagnetic.Analog.Interfaces.OnePort (pins p, n; v = p.v - n.v,
# i = p.i, p.i + n.i = 0) and adds C, Rleak and one equation. The
# {type: ..., <modifiers>} form of `extends` modifies what is inherited: here
# the start value of v.
#
# The capacitor, charged to 5 V, discharges through its own leakage
# (Rleak = 3 kOhm) and an external R = 1.5 kOhm in parallel: together
# 1 kOhm, so tau = 1 kOhm * 1 uF = 1 ms. Expected result:
#   cap.v = 5*exp(-t/1 ms) [V];  cap.v(1 ms) = 1.8393972 V;  R.i = cap.v/1.5 kOhm.
model: Extends
description: A leaky capacitor defined in the netlist by extending OnePort
uses: [ElectricalMagnetic.Analog.Basic]
models:
  LeakyCapacitor:
    description: Capacitor with a parallel leakage resistance
    extends: {type: ElectricalMagnetic.Analog.Interfaces.OnePort, v: {start: 5, fixed: true}}
    parameters:
      C: {value: 1 uF, unit: F, description: capacitance}
      Rleak: {value: 3 kOhm, unit: Ohm, description: leakage resistance}
    equations:
      - i = C*der(v) + v/Rleak
components:
  cap: {type: LeakyCapacitor}
  R: {type: Resistor, R: 1.5 kOhm}
  G: {type: Ground}
connections:
  - [cap.p, R.p]
  - [cap.n, R.n, G.p]
experiment: {startTime: 0, stopTime: 5 ms, interval: 10 us}
outputs: [cap.v, cap.i, R.i]
