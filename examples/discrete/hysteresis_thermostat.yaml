# A room heated by an on-off thermostat: Blocks.Logical.OnOffController
# (reference 10, bandwidth 2) switches a heater through Blocks.Math.BooleanToReal
# on the room's temperature above ambient, a Blocks.Continuous.FirstOrder
# tau*der(y) = dT*q - y (dT = 20 K at full heat, tau = 100 s, y(0) = 5 K).
#
# Expected: the heater is on from the start until y reaches 11, then y
# oscillates between the band edges 9 and 11; heating 9 -> 11 takes
# tau*ln((20-9)/(20-11)) = tau*ln(11/9), cooling 11 -> 9 takes tau*ln(11/9):
# period 2*tau*ln(11/9) = 40.1341 s. First switch-off at tau*ln(15/9) = 51.0826 s.
model: HysteresisThermostat
description: On-off temperature control with a 2 K band
uses: [Blocks.Sources, Blocks.Logical, Blocks.Math, Blocks.Continuous]
components:
  setPoint: {type: Constant, k: 10}
  thermostat: {type: OnOffController, bandwidth: 2}
  heater: {type: BooleanToReal, realTrue: 20}
  room: {type: FirstOrder, k: 1, T: 100, y_start: 5}
connections:
  - [setPoint.y, thermostat.reference]
  - [thermostat.y, heater.u]
  - [heater.y, room.u]
  - [room.y, thermostat.u]
experiment: {startTime: 0, stopTime: 300, interval: 0.5 s, tolerance: 1e-8}
outputs: [room.y, thermostat.y, heater.y]
