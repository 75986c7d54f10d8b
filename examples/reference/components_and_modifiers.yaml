# Components and modifiers (docs/netlist-reference.md, "components").
#
# Shows: `type` as a full dotted name (no `uses` needed) or as a last part
# under a package listed in `uses`; parameter modifiers (`R: 2 kOhm`), a
# variable modifier (`v: {start: 3, fixed: true}` on the capacitor), and a
# sensor whose output signal is written to the result.
#
# A capacitor charged to 3 V discharges through R = 2 kOhm; C = 0.5 uF, so
# tau = 1 ms. Expected result:
#   C.v = 3*exp(-t/tau) [V] = vs.v;  C.v(1 ms) = 1.1036383 V, C.v(3 ms) = 0.14936121 V.
model: ComponentsAndModifiers
description: Type names, parameter modifiers and variable modifiers
uses: [ElectricalMagnetic.Analog.Basic]
components:
  R: {type: Resistor, R: 2 kOhm}
  C: {type: ElectricalMagnetic.Analog.Basic.Capacitor, C: 0.5 uF, v: {start: 3, fixed: true}}
  vs: {type: ElectricalMagnetic.Analog.Sensors.VoltageSensor}
  G: {type: Ground}
connections:
  - [R.p, C.p, vs.p]
  - [R.n, C.n, vs.n, G.p]
experiment: {startTime: 0, stopTime: 5 ms, interval: 10 us}
outputs: [C.v, vs.v]
