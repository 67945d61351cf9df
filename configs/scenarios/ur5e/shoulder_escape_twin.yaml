# Nonsingular twin of shoulder_escape.yaml: the same motion (2.5 s) from q3 = -50, q4 = 20 deg
# (q2 + q3 + q4 = -90 deg as at the singular start): h from -0.23 to -0.18 m, sigma_min >= 0.23 (IK).
base: shoulder_escape.yaml
scenario: ur5e_shoulder_escape_twin
description: nonsingular twin of ur5e_shoulder_escape (same motion from q3 = -50 deg)
initial:
  q_deg: [0, -60, -50, 20, 90, 0]
metrics: {window_from: shoulder_escape.yaml}
