# Nonsingular twin of elbow_escape.yaml: the same motion (2.5 s) from q3 = 30 deg. Along the
# path |s3| >= 0.5, sigma_min >= 0.17 (IK).
base: elbow_escape.yaml
scenario: ur5e_elbow_escape_twin
description: nonsingular twin of ur5e_elbow_escape (same motion from q3 = 30 deg)
initial:
  q_deg: [0, -30, 30, -60, 90, 0]
metrics: {window_from: elbow_escape.yaml}
