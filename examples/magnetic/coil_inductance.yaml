# A coil of N turns on a constant reluctance, charged by a voltage step through
# a resistor: the magnetic circuit behaves as an inductor L = N^2/R_m.
#
# Shows: ElectroMagneticConverter coupling an electrical and a magnetic
# network, the magnetic Ground, and a ConstantReluctance.
#
# Expected result (N = 100, R_m = 1e6 1/H: L = N^2/R_m = 10 mH; R = 10 Ohm:
# tau = L/R = 1 ms; step of 10 V at t = 0, coil.i(0) = 0):
#   coil.i     = 10 V/R * (1 - exp(-t/tau))  [A]    e.g. 0.6321206 A at 1 ms, 0.9932621 A at 5 ms
#   coil.v     = 10 V * exp(-t/tau)          [V]
#   core.Phi   = N*coil.i/R_m                [Wb]   (flux through the reluctance)
#   coil.L_stat = N^2/R_m = 0.01 H once coil.i > 0
model: CoilInductance
description: coil of N turns on a constant reluctance driven by a voltage step through a resistor
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources,
       ElectricalMagnetic.Magnetic.FluxTubes]
parameters:
  N0: {value: 100, description: number of turns}
  R_m0: {value: 1e6, unit: 1/H, description: reluctance of the magnetic circuit}
components:
  V: {type: StepVoltage, V: 10, startTime: 0}
  R: {type: Resistor, R: 10}
  G: {type: Ground}
  coil: {type: Basic.ElectroMagneticConverter, N: N0}
  core: {type: Basic.ConstantReluctance, R_m: R_m0}
  magneticGround: {type: Basic.Ground}
connections:
  - [V.p, R.p]
  - [R.n, coil.p]
  - [coil.n, V.n, G.p]
  - [coil.port_p, core.port_p]
  - [coil.port_n, core.port_n, magneticGround.port]
initial:
  - coil.i = 0
experiment: {startTime: 0, stopTime: 5 ms, interval: 10 us, tolerance: 1e-10}
outputs: [coil.i, coil.v, core.Phi, core.V_m, coil.L_stat]
