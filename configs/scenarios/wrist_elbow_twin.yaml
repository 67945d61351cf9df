# Nonsingular twin of wrist_elbow.yaml, the baseline of its claim: the same displacement and
# rotation, written in the same frame {1} (the same here: same q1), the same 2.5 s and
# conditions, from q3 = 120 deg and q5 = -60 deg: along the path (IK) |elbow_m| >= 0.20 m and
# |S5| >= 0.86, far above the detector's exit thresholds (0.05 m, 0.17). Metrics over
# wrist_elbow's singular window.
base: wrist_elbow.yaml
scenario: wrist_elbow_twin
description: nonsingular twin of wrist_elbow (same motion from q3 = 120 deg, q5 = -60 deg)
initial:
  q_deg: [90, -20, 120, 0, -60, 0]
metrics: {window_from: wrist_elbow.yaml}
