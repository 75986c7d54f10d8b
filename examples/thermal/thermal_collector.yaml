# Three bodies at 400 K, 300 K and 350 K, each joined through its own thermal
# conductor to one Thermal.HeatTransfer.Components.ThermalCollector (m = 3),
# whose port_b carries the common node temperature to a sensor.
#
# Shows: a connector array sized by a parameter (collector.port_a[1..m],
# each addressed by its index), the collector's equal temperatures and
# balanced heat flows.
#
# Expected result. The collector stores nothing, so its heat flows sum to
# zero: the node is at T_node = sum(G_k*T_k)/sum(G_k) and the energy
# sum(C_k*T_k) stays constant. Each body has the same time constant
# tau = C_k/G_k = 100 s, so T_node = sum(C_k*T_k)/sum(C_k) is the weighted
# mean at all times,
#   T_mean = (1000*400 + 2000*300 + 3000*350)/6000 = 341.6667 K,
# and every body relaxes to it exponentially:
#   Ck.T = T_mean + (T_k(0) - T_mean)*exp(-t/tau),
# e.g. C1.T(100 s) = 341.6667 + 58.3333*exp(-1) = 363.1263 K; the heat flow
# out of body 1, G1.Q_flow = G_1*(C1.T - T_mean), starts at 583.333 W, and
# collector.port_b.Q_flow = 0 (the sensor takes no heat).
model: ThermalCollectorStar
description: Three heat capacitors joined through conductors into one thermal collector
uses: [Thermal.HeatTransfer.Components, Thermal.HeatTransfer.Sensors]
components:
  C1: {type: HeatCapacitor, C: 1000, T: {start: 400, fixed: true}}
  C2: {type: HeatCapacitor, C: 2000, T: {start: 300, fixed: true}}
  C3: {type: HeatCapacitor, C: 3000, T: {start: 350, fixed: true}}
  G1: {type: ThermalConductor, G: 10}
  G2: {type: ThermalConductor, G: 20}
  G3: {type: ThermalConductor, G: 30}
  collector: {type: ThermalCollector, m: 3}
  node: {type: TemperatureSensor}
connections:
  - [C1.port, G1.port_a]
  - [C2.port, G2.port_a]
  - [C3.port, G3.port_a]
  - [G1.port_b, collector.port_a[1]]
  - [G2.port_b, collector.port_a[2]]
  - [G3.port_b, collector.port_a[3]]
  - [collector.port_b, node.port]
experiment: {startTime: 0, stopTime: 1000, interval: 1, tolerance: 1e-8}
outputs: [C1.T, C2.T, C3.T, node.T, G1.Q_flow, G2.Q_flow, G3.Q_flow, collector.port_b.Q_flow]
