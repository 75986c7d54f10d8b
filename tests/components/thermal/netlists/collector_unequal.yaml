# Three heat capacitors with different time constants C_k/G_k (50, 200 and
# 25 s), each through its conductor into a ThermalCollector (m = 3) whose
# port_b is left open (no heat flows out of it). The node temperature is then
# T_node = sum(G_k*T_k)/sum(G_k) at every instant, the energy sum(C_k*T_k)
# is conserved, and all temperatures tend to the C-weighted mean
#   (500*400 + 4000*300 + 1000*350)/5500 = 318.1818 K.
model: CollectorUnequal
uses: [Thermal.HeatTransfer.Components, Thermal.HeatTransfer.Sensors]
components:
  C1: {type: HeatCapacitor, C: 500, T: {start: 400, fixed: true}}
  C2: {type: HeatCapacitor, C: 4000, T: {start: 300, fixed: true}}
  C3: {type: HeatCapacitor, C: 1000, T: {start: 350, fixed: true}}
  G1: {type: ThermalConductor, G: 10}
  G2: {type: ThermalConductor, G: 20}
  G3: {type: ThermalConductor, G: 40}
  collector: {type: ThermalCollector}
connections:
  - [C1.port, G1.port_a]
  - [C2.port, G2.port_a]
  - [C3.port, G3.port_a]
  - [G1.port_b, collector.port_a[1]]
  - [G2.port_b, collector.port_a[2]]
  - [G3.port_b, collector.port_a[3]]
experiment: {startTime: 0, stopTime: 3000, interval: 5, tolerance: 1e-9}
outputs: [C1.T, C2.T, C3.T, collector.port_b.T, collector.port_a[*].T, collector.port_a[*].Q_flow, collector.port_b.Q_flow]
