# The paper's experiments (figures A1-A8, and the head and combined singularities it names), each
# run under every controller: the paper's row collapse (switched and blended) against plain OSC
# (the control), damped least squares, a joint-space fallback and an SVD-based collapse.
# Scenario files state their conditions: realistic by default (friction, 5 % inertial model
# error, encoder quantization and noise, 1 kHz); configs/bench/ideal.yaml runs the ideal variants.
bench: paper
conditions: >-
  Realistic: plant friction on (viscous + Coulomb, not compensated), controller model with 5 %
  mass and inertia error per link (drawn per seed), q quantized at 1e-4 rad plus 2e-5 rad noise,
  q' noise 2e-3 rad/s, 1 kHz control, no delay, wrist-centre control point, gains kp 400 kv 40.
repeats: 1
seed: 1
scenarios:
  - ../scenarios/nonsingular.yaml
  - ../scenarios/wrist_feasible.yaml
  - ../scenarios/wrist_escape.yaml
  - ../scenarios/elbow_escape.yaml
  - ../scenarios/head_escape.yaml
  - ../scenarios/wrist_elbow.yaml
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
