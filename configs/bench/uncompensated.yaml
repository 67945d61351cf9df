# Stress variant of paper.yaml: the same realistic scenarios with the friction compensation OFF
# (the `control` override replaces the scenarios' control block whole: same rate and gains,
# friction_compensation none). Plant friction, stiction, model error, quantisation and noise as
# in paper.yaml. Shows what an uncompensated controller does; not the paper's conditions.
bench: paper_uncompensated
conditions: >-
  Realistic, friction NOT compensated: plant friction (viscous + Coulomb) with stiction, no
  friction compensation in the controller; controller model with 5 % mass and inertia error per
  link (drawn per seed); q quantized at 1e-4 rad plus 2e-5 rad noise; q' from differenced
  encoder counts with the stated filter; 1 kHz control, no delay, gains kp 400 kv 40.
repeats: 10
seed: 1
overrides:
  control:
    rate_hz: 1000
    gains: {kp_pos: 400, kv_pos: 40, kp_ori: 400, kv_ori: 40}
    friction_compensation: none
scenarios:
  - ../scenarios/nonsingular.yaml
  - ../scenarios/wrist_feasible.yaml
  - ../scenarios/wrist_feasible_twin.yaml
  - ../scenarios/wrist_escape.yaml
  - ../scenarios/wrist_escape_twin.yaml
  - ../scenarios/elbow_escape.yaml
  - ../scenarios/elbow_escape_twin.yaml
  - ../scenarios/head_escape.yaml
  - ../scenarios/head_escape_twin.yaml
  - ../scenarios/wrist_elbow.yaml
  - ../scenarios/wrist_elbow_twin.yaml
controllers:
  - label: osc_plain
    description: plain OSC, no singularity handling (the control)
    strategy: {name: osc_plain}
  - label: row_collapse
    description: the paper's row collapse, switched, with the escape potentials
    strategy: {name: row_collapse, params: {blend: false}}
    potentials: [{name: wrist_escape}, {name: head_escape}, {name: elbow_escape}]
  - label: row_collapse_blend
    description: row collapse with the degenerate direction ramped in and out
    strategy: {name: row_collapse, params: {blend: true}}
    potentials: [{name: wrist_escape}, {name: head_escape}, {name: elbow_escape}]
  - label: dls
    description: damped least squares, variable damping from sigma_min
    strategy: {name: dls, params: {mode: variable}}
  - label: joint_fallback
    description: joint-space computed torque to the IK solution inside the singular region
    strategy: {name: joint_fallback}
  - label: svd_collapse
    description: degenerate directions from the SVD of the homogeneous J, with the potentials
    strategy: {name: svd_collapse}
    potentials: [{name: wrist_escape}, {name: head_escape}, {name: elbow_escape}]
# The claims of paper.yaml (labels, metrics, floors, factors), read from there: one frozen list.
claims_from: paper.yaml
