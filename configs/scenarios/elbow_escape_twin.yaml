# Nonsingular twin of elbow_escape.yaml, the baseline of its claim: the same displacement
# (10 cm toward the base along x of {B}, in 2.5 s), the same conditions, from the elbow bent to
# q3 = 120 deg (27 deg from the stretch; |elbow_m| >= 0.20 m along the path, four times the
# detector's exit threshold 0.05 m). {B} is the frame of the twin's own start ({2} turned by
# beta about its vertical y axis; x_B points from the base toward the wrist centre). Metrics
# over elbow_escape's singular window.
base: elbow_escape.yaml
scenario: elbow_escape_twin
description: nonsingular twin of elbow_escape (same displacement from q3 = 120 deg)
initial:
  q_deg: [90, -20, 120, 0, -45, 0]
metrics: {window_from: elbow_escape.yaml}
