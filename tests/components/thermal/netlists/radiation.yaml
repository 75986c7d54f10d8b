# Two bodies exchanging heat by radiation only. At t = 0 the exchanged heat
# flow is Gr*sigma*(Ta^4 - Tb^4) = 0.01*5.670374419e-8*(1000^4 - 300^4)
# = 562.44 W, so der(A.T) = -0.56244 K/s and der(B.T) = +1.12488 K/s;
# A.C*A.T + B.C*B.T stays constant.
model: Radiation
uses: [Thermal.HeatTransfer.Components]
components:
  A: {type: HeatCapacitor, C: 1000, T: {start: 1000, fixed: true}}
  B: {type: HeatCapacitor, C: 500, T: {start: 300, fixed: true}}
  Rad: {type: BodyRadiation, Gr: 0.01}
connections:
  - [A.port, Rad.port_a]
  - [Rad.port_b, B.port]
experiment: {startTime: 0, stopTime: 20, interval: 0.01, tolerance: 1e-8}
outputs: [A.T, B.T, A.der_T, B.der_T, Rad.Q_flow]
