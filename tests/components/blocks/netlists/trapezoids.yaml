# Blocks.Sources.Trapezoid in four shapes, sampled on a 10 ms grid from -5 ms
# on (so no grid time falls on an edge; --event-rows gives the edges' rows):
#   shaped:   amplitude 2, rising 0.1 s, width 0.2 s, falling 0.3 s, period 1 s,
#             nperiod 2, offset 0.5, startTime 0.25 s
#   square:   the defaults (rising = falling = 0, width 0.5 s, period 1 s)
#   triangle: rising 0.5 s, width 0, falling 0.5 s: the falling end meets the next period's start
#   cut:      rising 0.2 s, width 0.5 s, falling 0.6 s, period 1 s: the falling edge is cut
#             off by the next period (at y = amplitude*(1.3 - 1)/0.6 = 0.5)
model: Trapezoids
uses: [Blocks.Sources]
components:
  shaped: {type: Trapezoid, amplitude: 2, rising: 0.1, width: 0.2, falling: 0.3, period: 1,
           nperiod: 2, offset: 0.5, startTime: 0.25}
  square: {type: Trapezoid}
  triangle: {type: Trapezoid, rising: 0.5, width: 0, falling: 0.5}
  cut: {type: Trapezoid, rising: 0.2, width: 0.5, falling: 0.6}
experiment: {startTime: -5 ms, stopTime: 3.495, interval: 10 ms, tolerance: 1e-8}
outputs: [shaped.y, square.y, triangle.y, cut.y, shaped.count]
