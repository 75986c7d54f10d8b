# A saturable inductor: a coil on a solid cylindrical core of electric sheet
# M350-50A with non-linear permeability, driven by a 50 Hz cosine voltage.
#
# Shows: a FixedShape flux tube (HollowCylinderAxialFlux) with
# nonLinearPermeability and a record parameter given by name
# (material: Material.SoftMagnetic.ElectricSheet.M350_50A).
#
# Expected result: the core flux follows the time integral of the voltage,
#   core.Phi ~ V/(N*2*pi*f) * sin(2*pi*f*t) = 5.09e-4 Wb peak, core.B ~ 1.62 T peak
# (the 0.1 Ohm resistor takes at most ~0.2 V), and at every instant the core's
# flux density B = Phi/A and field strength H = V_m/l lie on the material's
# B-H curve of Material.SoftMagnetic.mu_rApprox:
#   B = mu_0*mu_r(B)*H,  mu_r(B) = 1 + (mu_i - 1 + c_a*B_N)/(1 + c_b*B_N + B_N^n),
#   B_N = |B/B_myMax|, M350-50A: mu_i = 1210, B_myMax = 1.16 T, c_a = 24630, c_b = 2.44, n = 14.
# mu_r rises from mu_i = 1210 at B = 0 to ~7e3 near 0.85 T and falls to ~3.1e2
# at the 1.62 T peaks, so the current coil.i is sharply peaked: ~2 A at the
# flux maxima (t = 5, 15, 25, 35 ms), ~50 mA at half the peak flux.
model: SaturableInductor
description: coil on an M350-50A core with non-linear permeability driven by a sine voltage
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources,
       ElectricalMagnetic.Magnetic.FluxTubes]
components:
  V: {type: SineVoltage, V: 32, f: 50, phase: 1.5707963267948966}
  R: {type: Resistor, R: 0.1}
  G: {type: Ground}
  coil: {type: Basic.ElectroMagneticConverter, N: 200}
  core:
    type: Shapes.FixedShape.HollowCylinderAxialFlux
    l: 0.1
    r_i: 0
    r_o: 10 mm
    nonLinearPermeability: true
    material: Material.SoftMagnetic.ElectricSheet.M350_50A
  magneticGround: {type: Basic.Ground}
connections:
  - [V.p, R.p]
  - [R.n, coil.p]
  - [coil.n, V.n, G.p]
  - [coil.port_p, core.port_p]
  - [coil.port_n, core.port_n, magneticGround.port]
initial:
  - coil.i = 0
experiment: {startTime: 0, stopTime: 40 ms, interval: 0.1 ms, tolerance: 1e-8}
outputs: [coil.i, coil.v, core.Phi, core.V_m, core.B, core.H, core.mu_r]
