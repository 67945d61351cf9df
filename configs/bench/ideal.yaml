# The ideal variants of paper.yaml: the same scenarios and controllers with an exact controller
# model, no noise and no friction (configs/scenarios/ideal/), to separate what the strategies do
# from what the imperfections do. Two repeats: the ideal runs do not depend on the seed, so both
# are equal and the 95 % interval of the claims has zero width (one repeat gives no interval).
bench: paper_ideal
conditions: >-
  Ideal: exact controller model, no sensor noise or quantization, no friction (so no friction
  compensation), 1 kHz control, no delay, wrist-centre control point, gains kp 400 kv 40.
repeats: 2
seed: 1
scenarios:
  - ../scenarios/ideal/nonsingular.yaml
  - ../scenarios/ideal/wrist_feasible.yaml
  - ../scenarios/ideal/wrist_feasible_twin.yaml
  - ../scenarios/ideal/wrist_escape.yaml
  - ../scenarios/ideal/wrist_escape_twin.yaml
  - ../scenarios/ideal/elbow_escape.yaml
  - ../scenarios/ideal/elbow_escape_twin.yaml
  - ../scenarios/ideal/head_escape.yaml
  - ../scenarios/ideal/head_escape_twin.yaml
  - ../scenarios/ideal/wrist_elbow.yaml
  - ../scenarios/ideal/wrist_elbow_twin.yaml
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
