# Values and units (docs/netlist-reference.md, "Values and units").
#
# Shows: plain numbers are SI; quantity strings ("1 kOhm", "470 nF", "2 ms",
# "5 kV") are converted to the SI unit of the parameter they set; a parameter
# may declare its own unit, and then a value written with another unit of the
# same dimension is converted ("0.5 ms" for a parameter in s).
#
# Expected result: a 5 kV step at t0 = 0.5 ms charges C through R with
# tau = 1 kOhm * 470 nF = 0.47 ms:
#   C.v = 5000*(1 - exp(-(t - t0)/tau))  [V] for t >= t0, 0 before;
# e.g. C.v(0.97 ms) = 3160.6028 V, C.v(2 ms) = 4794.4459 V.
model: ValuesAndUnits
description: Quantity strings converted to SI units
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources]
parameters:
  t0: {value: 0.5 ms, unit: s, description: step time}
components:
  V: {type: StepVoltage, V: 5 kV, startTime: t0}
  R: {type: Resistor, R: 1 kOhm}
  C: {type: Capacitor, C: 470 nF, v: {start: 0, fixed: true}}
  G: {type: Ground}
connections:
  - [V.p, R.p]
  - [R.n, C.p]
  - [C.n, V.n, G.p]
experiment: {startTime: 0, stopTime: 2 ms, interval: 10 us}
outputs: [V.v, C.v]
