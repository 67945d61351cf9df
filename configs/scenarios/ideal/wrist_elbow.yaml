# The ideal variant of ../wrist_elbow.yaml (same scenario name, so the bench report compares like with like):
# exact controller model, no noise, no friction, hence no friction compensation.
base: ../wrist_elbow.yaml
control:
  rate_hz: 1000
  gains: {kp_pos: 400, kv_pos: 40, kp_ori: 400, kv_ori: 40}
imperfections: {}
