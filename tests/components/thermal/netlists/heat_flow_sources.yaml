# Heat flow sources into heat capacitors (C = 10 J/K, all starting at 300 K):
#   Ramp:   FixedHeatFlow 5 W, alpha = 0            -> T = 300 + 0.5*t
#   Growth: FixedHeatFlow 5 W, alpha = 0.01, T_ref = 300 K
#           C*der(T) = Q_flow*(1 + alpha*(T - T_ref)) -> T = 300 + 100*(exp(0.005*t) - 1)
#   Driven: PrescribedHeatFlow fed 5 W by a Constant, through a HeatFlowSensor,
#           watched by a TemperatureSensor and a Celsius.TemperatureSensor
#           -> the same ramp, Flow.Q_flow = 5 W, Sensor.T = T, SensorC.T = T - 273.15
model: HeatFlowSources
uses: [Thermal.HeatTransfer.Components, Thermal.HeatTransfer.Sources, Blocks.Sources]
components:
  Ramp: {type: HeatCapacitor, C: 10, T: {start: 300, fixed: true}}
  RampSource: {type: FixedHeatFlow, Q_flow: 5}
  Growth: {type: HeatCapacitor, C: 10, T: {start: 300, fixed: true}}
  GrowthSource: {type: FixedHeatFlow, Q_flow: 5, alpha: 0.01, T_ref: 300}
  Driven: {type: HeatCapacitor, C: 10, T: {start: 300, fixed: true}}
  DrivenSource: {type: PrescribedHeatFlow}
  Power: {type: Constant, k: 5}
  Flow: {type: Thermal.HeatTransfer.Sensors.HeatFlowSensor}
  Sensor: {type: Thermal.HeatTransfer.Sensors.TemperatureSensor}
  SensorC: {type: Thermal.HeatTransfer.Celsius.TemperatureSensor}
connections:
  - [RampSource.port, Ramp.port]
  - [GrowthSource.port, Growth.port]
  - [Power.y, DrivenSource.Q_flow]
  - [DrivenSource.port, Flow.port_a]
  - [Flow.port_b, Driven.port, Sensor.port, SensorC.port]
experiment: {startTime: 0, stopTime: 20, interval: 0.1, tolerance: 1e-8}
outputs: [Ramp.T, Growth.T, Driven.T, Flow.Q_flow, Sensor.T, SensorC.T]
