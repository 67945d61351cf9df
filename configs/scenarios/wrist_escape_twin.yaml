# Nonsingular twin of wrist_escape.yaml, the baseline of its claim: the same rotation (30 deg
# about x of {4}, 2.5 s; {4} does not depend on q5, so the frame is the same), the same
# conditions, from q5 = -60 deg. Along the path (IK) q5 stays between -60 and -65 deg (|S5| >= 0.86)
# and the arm far from head and elbow lock. Metrics over wrist_escape's singular window.
base: wrist_escape.yaml
scenario: wrist_escape_twin
description: nonsingular twin of wrist_escape (same rotation from q5 = -60 deg)
initial:
  q_deg: [90, -30, 150, 0, -60, 0]
metrics: {window_from: wrist_escape.yaml}
