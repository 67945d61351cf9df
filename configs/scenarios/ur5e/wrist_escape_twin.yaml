# Nonsingular twin of wrist_escape.yaml: the same motion (30 deg about x0, 2.5 s) from q5 = -60
# deg. Along the path |s5| >= 0.86, sigma_min >= 0.41 (IK).
base: wrist_escape.yaml
scenario: ur5e_wrist_escape_twin
description: nonsingular twin of ur5e_wrist_escape (same motion from q5 = -60 deg)
initial:
  q_deg: [0, -60, 90, -30, -60, 0]
metrics: {window_from: wrist_escape.yaml}
