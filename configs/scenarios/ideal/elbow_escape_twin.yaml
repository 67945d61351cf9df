# The ideal variant of ../elbow_escape_twin.yaml: exact controller model, no noise, no friction, hence
# no friction compensation; metrics over the singular window of ideal/elbow_escape.yaml.
base: ../elbow_escape_twin.yaml
control:
  rate_hz: 1000
  gains: {kp_pos: 400, kv_pos: 40, kp_ori: 400, kv_ori: 40}
imperfections: {}
metrics: {window_from: elbow_escape.yaml}
