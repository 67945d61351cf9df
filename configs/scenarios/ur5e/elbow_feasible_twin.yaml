# Nonsingular twin of elbow_feasible.yaml: the same motion (40 deg about y0, tool0 fixed, 3.0 s)
# from q3 = 50 deg. Along the path q3 runs from 50 to 38.7 deg (IK), |s3| >= 0.62,
# sigma_min >= 0.21.
base: elbow_feasible.yaml
scenario: ur5e_elbow_feasible_twin
description: nonsingular twin of ur5e_elbow_feasible (same motion from q3 = 50 deg)
initial:
  q_deg: [0, -33.842216841384, 50, 143.726191741707, 90, 0]
metrics: {window_from: elbow_feasible.yaml}
