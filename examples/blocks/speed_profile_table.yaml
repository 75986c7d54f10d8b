# A speed profile from a CSV file (docs/netlist-reference.md, "Tables").
#
# Shows: Blocks.Sources.CombiTimeTable reading `fileName:` (relative to this
# netlist; a header row and # comments are skipped), `columns` choosing the
# table columns of the outputs y[1], y[2], `timeScale` (the file's time is in
# minutes), a repeated time row as a jump (the notch drops to 0 at 8 min), and
# the table's breakpoints as time events that the solver hits exactly, and a
# String parameter naming the file, so a batch of runs can change the route:
#   causeway simulate speed_profile_table.yaml --set route=data/speed_profile_short.csv
# (a --set file name is relative to the current folder). After the table's
# last row the speed holds (extrapolation: HoldLastPoint).
#
# The distance is the area under the profile: 180 s accelerating to 97.2 m/s
# (8748 m), 300 s at 97.2 m/s (29160 m), 180 s braking (8748 m): 46656 m at
# t = 660 s; the notch is 1 up to 480 s and 0 from then on (the row at 480 s
# after the event). Checked by tests/e2e/tables_test.cpp.
model: SpeedProfile
description: A station-to-station speed profile from a CSV file, integrated to distance
uses: [Blocks.Sources, Blocks.Continuous]
parameters:
  route: {value: data/speed_profile.csv, type: String, description: the speed profile's CSV file}
components:
  profile: {type: CombiTimeTable, fileName: route, columns: [2, 3], timeScale: 60, extrapolation: HoldLastPoint}
  distance: {type: Integrator}
connections:
  - [profile.y[1], distance.u]
experiment: {stopTime: 660, interval: 10, tolerance: 1e-8}
outputs: [profile.y[1], profile.y[2], distance.y]
