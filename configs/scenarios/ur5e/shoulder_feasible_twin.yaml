# Nonsingular twin of shoulder_feasible.yaml: the same motion (16 cm along -x0 at constant
# orientation, 3.0 s) from tool0 23 cm further along -x0 (same orientation): h runs from -0.15
# to -0.31 m (IK), sigma_min >= 0.20.
base: shoulder_feasible.yaml
scenario: ur5e_shoulder_feasible_twin
description: nonsingular twin of ur5e_shoulder_feasible (same motion 23 cm further out)
initial:
  q_deg: [0, -45.304788825677, -84.03402079105, 39.338809616727, 90, 0]
metrics: {window_from: shoulder_feasible.yaml}
