# Nonsingular twin of head_escape.yaml, the baseline of its claim: the same displacement (6 cm
# along y of {1}, 2.5 s; {1} depends on q1 only, the same here), the same conditions, from the
# shoulder at q2 = -30 deg instead of -60 deg: the head-lock measure is 0.375 m at the start and
# stays above it along the path (IK), five times the detector's exit threshold 0.07 m. Metrics
# over head_escape's singular window.
base: head_escape.yaml
scenario: head_escape_twin
description: nonsingular twin of head_escape (same displacement from q2 = -30 deg)
initial:
  q_deg: [90, -30, 32.8189376, 0, -45, 0]
metrics: {window_from: head_escape.yaml}
