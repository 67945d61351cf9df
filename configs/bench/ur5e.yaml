# The UR5e (robots/ur5e/ur5e.urdf + ur5e.sidecar.yaml) at its three singularities (det J =
# a2 a3 s3 s5 (a2 c2 + a3 c23 + d5 s234)): wrist s5 = 0, elbow s3 = 0 and shoulder (the point where
# the axes of joints 5 and 6 meet in the plane of axes 1 and 2), each with a feasible path through
# it and an escape from it, each beside its nonsingular twin (configs/scenarios/ur5e/), run under
# every generic controller: those that need no puma_geometry (the PUMA's spherical wrist and
# shoulder offset), so not row_collapse nor the PUMA's escape potentials. The host measures every
# run with the generic detector (sigma_min of diag(I/L, I) J below 0.04, L = 0.5 m;
# docs/scenario-config.md). svd_collapse runs alone and with the generic escape potential
# singular_escape (the PUMA's escape potentials need puma_geometry).
# Realistic conditions, stated in the scenario files (the PUMA benches' own, for comparability).
bench: ur5e
conditions: >-
  Realistic (the PUMA benches' conditions): plant friction (viscous + Coulomb, sidecar values,
  representative: UR publishes none) with a breakaway (stiction) term; friction COMPENSATED by the
  controller from its own model (coefficients with a seeded 20 % per-joint error); controller
  model with 5 % mass and inertia error per link (drawn per seed); q quantized at 1e-4 rad plus
  2e-5 rad noise; q' from differenced encoder counts with the stated filter (docs/plant.md);
  1 kHz control, no delay, control point tool0 (the flange centre), gains kp 400 kv 40.
repeats: 10    # paired repeats: common random numbers per scenario and repeat, twins included
seed: 1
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
  - label: svd_collapse_escape
    description: svd_collapse with the generic escape potential singular_escape
    strategy: {name: svd_collapse}
    potentials: [{name: singular_escape}]
# The claims of configs/bench/paper.yaml asked of the UR5e, in the same kinds, metrics, floors and
# factor (docs/benchmark-claims.md says how each is judged), written before the bench was run:
# a feasible path through each singularity tracks no worse than its twin; an escape from each
# reaches the goal; plain OSC fails near one; re-anchoring keeps the torques within the limits.
claims:
  - id: ur5e_feasible_wrist
    label: "UR5e, feasible path through the wrist singularity s5 = 0: errors no larger than on the same path away from it"
    kind: twin
    scenario: ur5e_wrist_feasible
    twin: ur5e_wrist_feasible_twin
    metrics: [{name: win_rms_pos_err_ref_mm, floor: 1.0}, {name: win_rms_ori_err_ref_deg, floor: 0.5}]
    factor: 1.5
    controllers: [osc_plain, dls, joint_fallback, svd_collapse, svd_collapse_escape]
  - id: ur5e_feasible_elbow
    label: "UR5e, feasible path through the elbow singularity s3 = 0: errors no larger than on the same path away from it"
    kind: twin
    scenario: ur5e_elbow_feasible
    twin: ur5e_elbow_feasible_twin
    metrics: [{name: win_rms_pos_err_ref_mm, floor: 1.0}, {name: win_rms_ori_err_ref_deg, floor: 0.5}]
    factor: 1.5
    controllers: [osc_plain, dls, joint_fallback, svd_collapse, svd_collapse_escape]
  - id: ur5e_feasible_shoulder
    label: "UR5e, feasible path through the shoulder singularity: errors no larger than on the same path away from it"
    kind: twin
    scenario: ur5e_shoulder_feasible
    twin: ur5e_shoulder_feasible_twin
    metrics: [{name: win_rms_pos_err_ref_mm, floor: 1.0}, {name: win_rms_ori_err_ref_deg, floor: 0.5}]
    factor: 1.5
    controllers: [osc_plain, dls, joint_fallback, svd_collapse, svd_collapse_escape]
  - id: ur5e_wrist_escape
    label: "UR5e, escape from the wrist singularity along the lost rotation: the goal is reached"
    kind: goal
    scenario: ur5e_wrist_escape
    twin: ur5e_wrist_escape_twin
    metrics: [{name: final_pos_err_mm, floor: 1.0}, {name: final_ori_err_deg, floor: 0.5}]
    factor: 1.5
    controllers: [osc_plain, dls, joint_fallback, svd_collapse, svd_collapse_escape]
  - id: ur5e_elbow_escape
    label: "UR5e, escape from the elbow singularity inward along the lost direction: the goal is reached"
    kind: goal
    scenario: ur5e_elbow_escape
    twin: ur5e_elbow_escape_twin
    metrics: [{name: final_pos_err_mm, floor: 1.0}, {name: final_ori_err_deg, floor: 0.5}]
    factor: 1.5
    controllers: [osc_plain, dls, joint_fallback, svd_collapse, svd_collapse_escape]
  - id: ur5e_shoulder_escape
    label: "UR5e, escape from the shoulder singularity outward along the lost direction: the goal is reached"
    kind: goal
    scenario: ur5e_shoulder_escape
    twin: ur5e_shoulder_escape_twin
    metrics: [{name: final_pos_err_mm, floor: 1.0}, {name: final_ori_err_deg, floor: 0.5}]
    factor: 1.5
    controllers: [osc_plain, dls, joint_fallback, svd_collapse, svd_collapse_escape]
  - id: ur5e_plain_osc_fails
    label: "UR5e, plain OSC (no handling) has large errors near the wrist singularity: its window error exceeds 1.5x its twin's"
    kind: exceeds_twin
    scenario: ur5e_wrist_feasible
    twin: ur5e_wrist_feasible_twin
    metrics: [{name: win_max_pos_err_mm, floor: 1.0}, {name: win_max_ori_err_deg, floor: 0.5}]
    factor: 1.5
    controllers: [osc_plain]
  - id: ur5e_exit_torque
    label: "UR5e, re-anchoring at every change of the active set keeps the commanded torque within the limits: peak |tau_cmd,i| / tau_max,i over each re-anchor cycle and 1/wn after it at most 1"
    kind: bound
    scenarios: [ur5e_wrist_feasible, ur5e_wrist_escape, ur5e_elbow_feasible, ur5e_elbow_escape, ur5e_shoulder_feasible, ur5e_shoulder_escape]
    metrics: [{name: peak_exit_torque_ratio, max: 1.0}]
    controllers: [joint_fallback, svd_collapse, svd_collapse_escape]
