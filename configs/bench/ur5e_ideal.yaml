# The UR5e bench (ur5e.yaml: the same scenarios, controllers and claims) under ideal
# conditions: exact controller model, no sensor noise or quantization, no friction (so no
# friction compensation). The runs do not depend on the seed, so two repeats are equal.
bench: ur5e_ideal
conditions: >-
  Ideal: exact controller model, no sensor noise or quantization, no friction (so no friction
  compensation), 1 kHz control, no delay, control point tool0, gains kp 400 kv 40.
repeats: 2
seed: 1
overrides:
  imperfections: {}
  control:
    rate_hz: 1000
    gains: {kp_pos: 400, kv_pos: 40, kp_ori: 400, kv_ori: 40}
scenarios:
  - ../scenarios/ur5e/nonsingular.yaml
  - ../scenarios/ur5e/wrist_feasible.yaml
  - ../scenarios/ur5e/wrist_feasible_twin.yaml
  - ../scenarios/ur5e/wrist_escape.yaml
  - ../scenarios/ur5e/wrist_escape_twin.yaml
  - ../scenarios/ur5e/elbow_feasible.yaml
  - ../scenarios/ur5e/elbow_feasible_twin.yaml
  - ../scenarios/ur5e/elbow_escape.yaml
  - ../scenarios/ur5e/elbow_escape_twin.yaml
  - ../scenarios/ur5e/shoulder_feasible.yaml
  - ../scenarios/ur5e/shoulder_feasible_twin.yaml
  - ../scenarios/ur5e/shoulder_escape.yaml
  - ../scenarios/ur5e/shoulder_escape_twin.yaml
controllers:
  - label: osc_plain
    description: plain OSC, no singularity handling (the control)
    strategy: {name: osc_plain}
  - label: dls
    description: damped least squares, variable damping from sigma_min
    strategy: {name: dls, params: {mode: variable}}
  - label: joint_fallback
    description: joint-space computed torque to the damped-Newton IK solution below sigma_min 0.04
    strategy: {name: joint_fallback, params: {detector: sigma_min}}
  - label: svd_collapse
    description: degenerate directions from the SVD of the homogeneous J removed (no potential)
    strategy: {name: svd_collapse}
claims_from: ur5e.yaml
