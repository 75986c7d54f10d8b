# Position(exact = true) moves a mass along s_ref = 0.1*sin(2*pi*t): the mass
# follows exactly, and the force the source applies is m*der(der(s_ref)) =
# -m*0.1*(2*pi)^2*sin(2*pi*t) (s_ref is differentiated twice, index 3).
model: PositionExact
uses: [Mechanics.Translational.Components, Mechanics.Translational.Sources, Blocks.Sources]
components:
  reference: {type: Sine, amplitude: 0.1, f: 1}
  position: {type: Position, exact: true}
  mass: {type: Mass, m: 2}
connections:
  - [reference.y, position.s_ref]
  - [position.flange, mass.flange_a]
experiment: {startTime: 0, stopTime: 2, interval: 10 ms, tolerance: 1e-8}
outputs: [mass.s, mass.v, mass.a, position.flange.f]
