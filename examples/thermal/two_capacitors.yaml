# Two bodies at different temperatures exchanging heat through a thermal
# conductor (after MSL Thermal.HeatTransfer.Examples.TwoMasses).
#
# Shows: the heat domain (HeatCapacitor, ThermalConductor, RelTemperatureSensor),
# initial temperatures given as variable modifiers in degC, and the derived
# variables of Element1D (G.Q_flow, G.dT).
#
# Expected result. Energy is conserved, C1*T1 + C2*T2 = const, so both
# temperatures approach the weighted mean
#   T_final = (C1*T1_0 + C2*T2_0)/(C1 + C2) = (15*373.15 + 5*273.15)/20 = 348.15 K (75 degC)
# exponentially with the time constant
#   tau = C1*C2/(G*(C1 + C2)) = 15*5/(10*20) = 0.375 s:
#   C1.T = T_final + (T1_0 - T_final)*exp(-t/tau) = 348.15 + 25*exp(-t/tau)  [K]
#   C2.T = T_final + (T2_0 - T_final)*exp(-t/tau) = 348.15 - 75*exp(-t/tau)  [K]
#   dT.T_rel = G.dT = 100*exp(-t/tau) [K],  G.Q_flow = G*G.dT = 1000*exp(-t/tau) [W]
# e.g. at t = tau: C1.T = 357.347 K, C2.T = 320.559 K; at t = 3 s both are
# within 0.03 K of 348.15 K.
model: TwoCapacitors
description: Two heat capacitors equalizing their temperatures through a thermal conductor
uses: [Thermal.HeatTransfer.Components, Thermal.HeatTransfer.Sensors]
parameters:
  G0: {value: 10, unit: W/K, description: thermal conductance between the bodies}
components:
  C1: {type: HeatCapacitor, C: 15, T: {start: 100 degC, fixed: true}}
  C2: {type: HeatCapacitor, C: 5, T: {start: 0 degC, fixed: true}}
  G: {type: ThermalConductor, G: G0}
  dT: {type: RelTemperatureSensor}
connections:
  - [C1.port, G.port_a, dT.port_a]
  - [G.port_b, C2.port, dT.port_b]
experiment: {startTime: 0, stopTime: 3, interval: 0.01, tolerance: 1e-8}
outputs: [C1.T, C2.T, G.Q_flow, G.dT, dT.T_rel]
