# Nonsingular twin of wrist_feasible.yaml: the same motion (40 cm along -y0 at constant
# orientation, 3.0 s) and conditions from q5 = -70 deg instead of -20 deg. Along the path q5 runs
# from -70 to -30.9 deg (IK), |s5| >= 0.51, sigma_min >= 0.29. Its metrics are taken over
# wrist_feasible's singular window.
base: wrist_feasible.yaml
scenario: ur5e_wrist_feasible_twin
description: nonsingular twin of ur5e_wrist_feasible (same motion from q5 = -70 deg)
initial:
  q_deg: [-20, -60, 90, -30, -70, 0]
metrics: {window_from: wrist_feasible.yaml}
