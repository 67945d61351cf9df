# The visual tests' scenario: the PUMA held at its zero pose qz (L-shaped, wrist lock q5 = 0)
# for a few cycles under plain OSC.
scenario: qz
description: the zero pose qz, held (tests/visual)
robot: ../../robots/puma560/puma560.yaml
initial:
  pose: qz
trajectory:
  waypoints:
    - {duration_s: 0.05, delta_position_m: [0, 0, 0]}
strategy:
  name: osc_plain
duration_s: 0.05
