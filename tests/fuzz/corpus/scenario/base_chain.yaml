# Accepted: a base two files deep (ideal/ -> its base), keys replaced over it.
base: ideal/wrist_escape.yaml
initial: {q_deg: [0, -30, 120, 0, 20, 0], qd_deg_s: [0, 0, 0, 0, 0, 0]}
control: {rate_hz: 2000}
duration_s: 0.5
