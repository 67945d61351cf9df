# The ideal variant of ../wrist_elbow_twin.yaml: exact controller model, no noise, no friction, hence
# no friction compensation; metrics over the singular window of ideal/wrist_elbow.yaml.
base: ../wrist_elbow_twin.yaml
control:
  rate_hz: 1000
  gains: {kp_pos: 400, kv_pos: 40, kp_ori: 400, kv_ori: 40}
imperfections: {}
metrics: {window_from: wrist_elbow.yaml}
