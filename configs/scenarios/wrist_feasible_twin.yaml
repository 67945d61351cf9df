# Nonsingular twin of wrist_feasible.yaml, the baseline of its claim: the same path (4 cm along x
# and 5 cm along z of {4}, 50 deg about y of {4}, 3.0 s), the same conditions, from the same pose
# but q5 = -75 deg instead of -25 deg ({4} does not depend on q5, so the frame is the same). Along
# the path q5 runs from -75 to -26 deg (IK), |S5| >= 0.44, more than twice the detector's exit
# threshold 0.17 (from q5 = -60, the first choice, it would end at -11 deg, |S5| = 0.19: too
# near). Its metrics are taken over wrist_feasible's singular window.
base: wrist_feasible.yaml
scenario: wrist_feasible_twin
description: nonsingular twin of wrist_feasible (same path from q5 = -75 deg)
initial:
  q_deg: [90, -30, 150, 0, -75, 0]
metrics: {window_from: wrist_feasible.yaml}
