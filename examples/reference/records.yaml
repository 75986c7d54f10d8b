# Records by name (docs/netlist-reference.md, "Records").
#
# Shows: a component with record fields (here a flux tube's `material`, whose
# fields are material.mu_i, material.B_myMax, ...) takes a record by its
# dotted name, `material: Material.SoftMagnetic.ElectricSheet.M350_50A` (the
# last parts alone work when they are unique), or a mapping of some or all of
# its fields; fields left out keep their defaults.
#
# One ramped flux, 0 to 0.5 mWb in 1 s, passes through two equal cylinders
# (r = 10 mm, l = 10 cm) in series: core1 gets M350-50A by name, core2 the
# same five numbers as a mapping. Expected result: core1.H = core2.H at every
# time; at t = 1 s, B = Phi/A = 1.5915494 T and, by MSL's mu_rApprox with the
# M350-50A coefficients (mu_i 1210, B_myMax 1.16 T, c_a 24630, c_b 2.44, n 14),
# mu_r = 398.23446 and H = B/(mu_0*mu_r) = 3180.3244 A/m.
model: Records
description: A material record given by name and by its fields
uses: [ElectricalMagnetic.Magnetic.FluxTubes, Blocks.Sources]
components:
  ramp: {type: Ramp, height: 0.5e-3, duration: 1}
  source: {type: Sources.SignalMagneticFlux}
  core1:
    type: Shapes.FixedShape.HollowCylinderAxialFlux
    l: 10 cm
    r_o: 10 mm
    material: Material.SoftMagnetic.ElectricSheet.M350_50A
  core2:
    type: Shapes.FixedShape.HollowCylinderAxialFlux
    l: 10 cm
    r_o: 10 mm
    material: {mu_i: 1210, B_myMax: 1.16, c_a: 24630, c_b: 2.44, n: 14}
  ground: {type: Basic.Ground}
connections:
  - [ramp.y, source.Phi]
  - [source.port_n, core1.port_p]
  - [core1.port_n, core2.port_p]
  - [core2.port_n, source.port_p, ground.port]
experiment: {startTime: 0, stopTime: 1, interval: 10 ms}
outputs: [core1.B, core1.mu_r, core1.H, core2.H]
