# A heating resistor on a constant voltage warms a thermal mass that loses
# heat to a fixed ambient temperature through a thermal conductor: an
# electro-thermal model with the resistance depending on the temperature.
#
# Shows: ElectricalMagnetic.Analog.Basic.HeatingResistor with its heatPort,
# coupling the electrical and the heat domains.
#
# Expected result. With x = C.T - T_amb (T_amb = T_ref = 293.15 K), the
# resistance is R = R_ref*(1 + alpha*x) and
#   C*der(x) = V^2/(R_ref*(1 + alpha*x)) - G*x.
# The steady state solves G*x*(1 + alpha*x) = V^2/R_ref, i.e.
#   0.002*x^2 + 0.5*x - 10 = 0  ->  x = (sqrt(0.33) - 0.5)/0.004 = 18.614066 K,
# so C.T -> 311.764066 K, R.R -> 10.744563 Ohm, and in the steady state the
# conductor carries all the loss power: Gamb.Q_flow = R.LossPower = 9.307033 W.
# The settling time constant is C/(G + alpha*V^2/(R_ref*(1 + alpha*x)^2)) = 37.4 s,
# so at t = 600 s the steady state is reached to 1e-5 K.
# Energy balance at every time t: the electrical energy int(R.LossPower dt)
# equals the heat stored C*(C.T(t) - C.T(0)) plus the heat conducted to the
# ambient int(Gamb.Q_flow dt).
model: HeatingResistor
description: Heating resistor on a constant voltage warming a thermal mass cooled to ambient
uses: [ElectricalMagnetic.Analog.Basic, ElectricalMagnetic.Analog.Sources,
       Thermal.HeatTransfer.Components, Thermal.HeatTransfer.Sources]
components:
  V: {type: ConstantVoltage, V: 10 V}
  R: {type: HeatingResistor, R_ref: 10 Ohm, T_ref: 293.15 K, alpha: 0.004}
  Gnd: {type: Ground}
  C: {type: HeatCapacitor, C: 20 J/K, T: {start: 293.15, fixed: true}}
  Gamb: {type: ThermalConductor, G: 0.5 W/K}
  Amb: {type: FixedTemperature, T: 20 degC}
connections:
  - [V.p, R.p]
  - [R.n, V.n, Gnd.p]
  - [R.heatPort, C.port, Gamb.port_a]
  - [Gamb.port_b, Amb.port]
experiment: {startTime: 0, stopTime: 600, interval: 0.1, tolerance: 1e-8}
outputs: [C.T, R.R, R.i, R.LossPower, Gamb.Q_flow, V.v, V.i]
