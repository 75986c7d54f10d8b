# Two bodies (C = 20 J/K, starting at 300 K), each with time constant 10 s:
#   Conv: cooled by Convection (Gc = 2 W/K from a Constant) to a fluid whose
#         temperature is prescribed as 300 + 10*sin(w*t), w = 2*pi*0.05 rad/s:
#         T = 300 + 10/(1 + (w*tau)^2)*(sin(w*t) - w*tau*cos(w*t) + w*tau*exp(-t/tau))
#   Res:  heated through a ThermalResistor (R = 0.5 K/W) from a fixed 350 K:
#         T = 350 - 50*exp(-t/tau)
model: ConvectionAndResistor
uses: [Thermal.HeatTransfer.Components, Thermal.HeatTransfer.Sources, Blocks.Sources]
components:
  Conv: {type: HeatCapacitor, C: 20, T: {start: 300, fixed: true}}
  Convection: {type: Convection}
  Gc: {type: Constant, k: 2}
  Fluid: {type: PrescribedTemperature}
  FluidT: {type: Sine, amplitude: 10, f: 0.05, offset: 300}
  Res: {type: HeatCapacitor, C: 20, T: {start: 300, fixed: true}}
  Resistor: {type: ThermalResistor, R: 0.5}
  Hot: {type: FixedTemperature, T: 350}
connections:
  - [Gc.y, Convection.Gc]
  - [FluidT.y, Fluid.T]
  - [Conv.port, Convection.solid]
  - [Convection.fluid, Fluid.port]
  - [Hot.port, Resistor.port_a]
  - [Resistor.port_b, Res.port]
experiment: {startTime: 0, stopTime: 60, interval: 0.1, tolerance: 1e-8}
outputs: [Conv.T, Convection.Q_flow, Res.T, Resistor.Q_flow]
