# The paper's experiments (figures A1-A8, and the head and combined singularities it names), each
# singular one beside its nonsingular twin, run under every controller: the paper's row collapse
# (switched and blended) against plain OSC (the control), damped least squares, a joint-space
# fallback and an SVD-based collapse. Realistic conditions, stated in the scenario files: plant
# friction with stiction, friction compensated by the controller from its own model with 20 %
# error, 5 % inertial model error, encoder quantisation and noise, q' from differenced counts.
# `./scripts/bench` runs this file; configs/bench/ideal.yaml and uncompensated.yaml the variants.
bench: paper
conditions: >-
  Realistic: plant friction (viscous + Coulomb, robot file) with a breakaway (stiction) term;
  friction COMPENSATED by the controller from its own model (viscous + Coulomb, coefficients with
  a seeded 20 % per-joint error; the stiction is not modelled) - an assumption: the paper does not
  say how its platform treated friction; controller model with 5 % mass and inertia error per
  link (drawn per seed); q quantized at 1e-4 rad plus 2e-5 rad noise; q' from differenced
  encoder counts with the stated filter (docs/plant.md); 1 kHz control, no delay, wrist-centre
  control point, gains kp 400 kv 40.
repeats: 10    # paired repeats: common random numbers per scenario and repeat, twins included
seed: 1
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
# The paper's claims, each judged against its nonsingular twin (the same motion, frame, duration
# and conditions from a start away from every singularity) on paired repeats (the twin runs with
# its scenario's seeds). Frozen before the benches were rerun: scripts/report.py reads the
# labels, metrics, floors and factors from here and holds none of its own.
#   kind twin:         d_r = e_r - max(factor e_twin_r, floor) per metric; holds when the upper 95 %
#                      bound of mean d is below 0 for every metric, does not hold when the lower
#                      bound is above 0 for one, inconclusive otherwise; a diverged, failed or
#                      crashed repeat counts against it.
#   kind exceeds_twin: the opposite sense (the control fails): holds when the lower bound is above
#                      0 for one metric, does not hold when the upper bound is below 0 for every one.
#   kind goal:         a repeat passes when the run reaches the goal (under the goal floors from
#                      time_to_goal_s to its end) with the final errors under the floors, whatever
#                      the transient, by its paired deadline; holds when every repeat passes, does
#                      not hold when a majority does not, inconclusive otherwise. The deadline, as
#                      time after the end of the reference in use (L = time_to_goal_s -
#                      reference_end_s), is L_r <= max(settle_s, factor L_twin_r): the run's own
#                      allowance settle_s (goal.settle_s, the one value the run status uses:
#                      goal_reached) or, when later, what its twin measured on the same repeat.
#                      Why: settle_s is the 2 % settling time of the ideal PD loop (goal.hpp);
#                      under stiction and a 20 % compensation error the last millimetre creeps at
#                      a rate set by friction, not by the singularity, and the twin (same motion,
#                      duration, seed, model and friction errors, away from every singularity)
#                      measures that creep. So the claim compares like with like, in the form of
#                      kind twin (d = L - max(factor L_twin, floor), the floor being settle_s),
#                      with no new constant. Under ideal conditions the twins settle within
#                      settle_s and the rule is the run status's. A twin that ran to its end
#                      without reaching the goal has a lateness beyond the time it had left: the
#                      deadline is then the end of the run (the run passes if it reaches the goal
#                      at all). A failed run fails its repeat; a failed twin fails the pair unless
#                      the run met its own deadline. The resolution is the run's hold after the
#                      path (1.5 s): a deadline past the run's end is the run's end.
#   kind bound:        a metric at most its maximum (`max`) on every listed scenario, no twin: per
#                      scenario, holds when every counted repeat is within, does not hold when a
#                      majority is not, inconclusive otherwise (also when none is counted); a
#                      failed repeat counts against, a null value (peak_exit_torque_ratio of a
#                      run without a re-anchor) is not counted; the claim holds when every
#                      scenario holds and does not hold when one does not.
# Floors 1 mm and 0.5 deg and the factor 1.5 are choices, not derived: quantisation alone gives
# about 0.1 mm and 0.02 deg, so the floors keep a twin that tracks almost perfectly from turning
# noise into a verdict, and 1.5 reads "not significantly larger" (Section 7) as at most half again.
# Window metrics (win_*) are taken over the singular scenario's window (from its reference path,
# +-0.2 s), the same for every controller and for the twin; _ref_ metrics are against the
# reference in use (restarted, what the paper plots).
claims:
  - id: feasible_wrist
    label: "Feasible path through wrist lock: errors no larger than on the same path away from it (Section 7, A3/A4 vs A1/A2)"
    kind: twin
    scenario: wrist_feasible
    twin: wrist_feasible_twin
    metrics: [{name: win_rms_pos_err_ref_mm, floor: 1.0}, {name: win_rms_ori_err_ref_deg, floor: 0.5}]
    factor: 1.5
    controllers: [row_collapse, row_collapse_blend, osc_plain, dls, joint_fallback, svd_collapse]
  - id: elbow_escape
    label: "Escape from elbow lock along the lost direction: errors no larger than on the same motion away from it (Section 7.1, A7/A8 vs A1/A2)"
    kind: twin
    scenario: elbow_escape
    twin: elbow_escape_twin
    metrics: [{name: win_rms_pos_err_ref_mm, floor: 1.0}, {name: win_rms_ori_err_ref_deg, floor: 0.5}]
    factor: 1.5
    controllers: [row_collapse, row_collapse_blend, osc_plain, dls, joint_fallback, svd_collapse]
  - id: wrist_escape
    label: "Escape from wrist lock along the lost rotation: the goal is reached, whatever the transient (Section 7.2, A5/A6)"
    kind: goal
    scenario: wrist_escape
    twin: wrist_escape_twin
    metrics: [{name: final_pos_err_mm, floor: 1.0}, {name: final_ori_err_deg, floor: 0.5}]
    factor: 1.5
    controllers: [row_collapse, row_collapse_blend, svd_collapse, osc_plain, dls, joint_fallback]
  - id: head_escape
    label: "Escape from head lock along y of {1} by joint 1: the goal is reached (Section 7.2, no figure)"
    kind: goal
    scenario: head_escape
    twin: head_escape_twin
    metrics: [{name: final_pos_err_mm, floor: 1.0}, {name: final_ori_err_deg, floor: 0.5}]
    factor: 1.5
    controllers: [row_collapse, row_collapse_blend, svd_collapse, osc_plain, dls, joint_fallback]
  - id: wrist_elbow
    label: "Wrist and elbow lock at once, both lost directions needed: the goal is reached (Section 4 names combinations; no figure)"
    kind: goal
    scenario: wrist_elbow
    twin: wrist_elbow_twin
    metrics: [{name: final_pos_err_mm, floor: 1.0}, {name: final_ori_err_deg, floor: 0.5}]
    factor: 1.5
    controllers: [row_collapse, row_collapse_blend, svd_collapse, osc_plain, dls, joint_fallback]
  - id: plain_osc_fails
    label: "Plain OSC (no handling) has large errors near a singularity (Sections 1, 4): its window error exceeds 1.5x its twin's"
    kind: exceeds_twin
    scenario: wrist_feasible
    twin: wrist_feasible_twin
    metrics: [{name: win_max_pos_err_mm, floor: 1.0}, {name: win_max_ori_err_deg, floor: 0.5}]
    factor: 1.5
    controllers: [osc_plain]
  - id: exit_torque
    label: "Re-anchoring at every change of the active set (exits, partial exits, entries) keeps the commanded torque within the limits (Section 8): peak |tau_cmd,i| / tau_max,i over each re-anchor cycle and 1/wn after it at most 1"
    kind: bound
    # Every scenario that enters or leaves a singular region; the controllers that re-anchor
    # (osc_plain and dls never do: their column is null). max 1 is the torque limit of the
    # robot file: above it the host clips (saturated). The issue states it for ideal
    # conditions; the realistic benches judge it too (the noise adds little at a re-anchor).
    scenarios: [wrist_feasible, wrist_escape, elbow_escape, head_escape, wrist_elbow]
    metrics: [{name: peak_exit_torque_ratio, max: 1.0}]
    controllers: [row_collapse, row_collapse_blend, svd_collapse, joint_fallback]
