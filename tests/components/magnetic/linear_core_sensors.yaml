# Test netlist: a coil of N = 50 turns on a linear Cuboid core (mu_rConst = 2000,
# l = 0.1 m, a = b = 0.02 m) with a flux sensor in the magnetic loop and a
# potential difference sensor across the core, charged through R = 1 Ohm by a
# 1 V step. L = N^2*mu_0*mu_rConst*a*b/l = 25.133 mH (MSL 4.0 mu_0),
# tau = L/R; fluxSensor.Phi = core.Phi = N*coil.i/R_m; potentialSensor.V_m = N*coil.i.
model: LinearCoreSensors
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources,
       ElectricalMagnetic.Magnetic.FluxTubes]
components:
  V: {type: StepVoltage, V: 1, startTime: 0}
  R: {type: Resistor, R: 1}
  G: {type: Ground}
  coil: {type: Basic.ElectroMagneticConverter, N: 50}
  fluxSensor: {type: Sensors.MagneticFluxSensor}
  core: {type: Shapes.FixedShape.Cuboid, nonLinearPermeability: false, mu_rConst: 2000,
         l: 0.1, a: 0.02, b: 0.02}
  potentialSensor: {type: Sensors.MagneticPotentialDifferenceSensor}
  magneticGround: {type: Basic.Ground}
connections:
  - [V.p, R.p]
  - [R.n, coil.p]
  - [coil.n, V.n, G.p]
  - [coil.port_p, fluxSensor.port_p]
  - [fluxSensor.port_n, core.port_p, potentialSensor.port_p]
  - [core.port_n, potentialSensor.port_n, coil.port_n, magneticGround.port]
initial:
  - coil.i = 0
experiment: {startTime: 0, stopTime: 10 ms, interval: 20 us, tolerance: 1e-10}
outputs: [coil.i, core.Phi, core.R_m, core.mu_r, fluxSensor.Phi, potentialSensor.V_m]
