# A forward-biased HeatingDiode (1 V through 100 Ohm) heats a small thermal
# mass (C = 0.01 J/K) cooled to 300.15 K (= TNOM) through G = 1e-3 W/K. At
# every instant the diode's operating point solves
#   (1 V - v)/100 Ohm = i(v, T),  T = C.T,
# with the MSL HeatingDiode characteristic i(v, T); the temperature settles
# (tau ~ C/G = 10 s; by 150 s to 1e-6 relative) where G*(T - 300.15) = v*i,
# a rise of about 1.75 K (v = 0.2314 V at 300.15 K, 0.2260 V at the end; i = 7.7 mA).
model: HeatingDiodeCircuit
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources,
       ElectricalMagnetic.Analog.Semiconductors, Thermal.HeatTransfer.Components,
       Thermal.HeatTransfer.Sources]
components:
  V: {type: ConstantVoltage, V: 1}
  R: {type: Resistor, R: 100}
  D: {type: HeatingDiode}
  Gnd: {type: Ground}
  C: {type: HeatCapacitor, C: 0.01, T: {start: 300.15, fixed: true}}
  G: {type: ThermalConductor, G: 1e-3}
  Amb: {type: FixedTemperature, T: 300.15}
connections:
  - [V.p, R.p]
  - [R.n, D.p]
  - [D.n, V.n, Gnd.p]
  - [D.heatPort, C.port, G.port_a]
  - [G.port_b, Amb.port]
experiment: {startTime: 0, stopTime: 150, interval: 0.5, tolerance: 1e-8}
outputs: [C.T, D.v, D.i, D.LossPower, G.Q_flow]
