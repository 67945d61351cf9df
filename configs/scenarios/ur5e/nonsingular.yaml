# UR5e (robots/ur5e/ur5e.urdf + ur5e.sidecar.yaml; joint angles are UR's DH angles).
# det J = a2 a3 s3 s5 h, h = a2 c2 + a3 c23 + d5 s234 (a2 = -0.425, a3 = -0.3922, d5 = 0.0997 m);
# lost direction u: left singular vector of the smallest singular value of diag(I/L, I) J,
# L = 0.5 m, [v/L; w] of tool0 in {0}. Numbers below: IK of the path (tests/scenarios/
# test_ur5e_scenarios.cpp checks them).
# A 6-DOF path far from every singularity, from the sidecar's `ready` pose: tool0 8 cm along
# x0, -10 cm along y0, 6 cm up, the hand turned 26.9 deg. Along it |s5| >= 0.93, |s3| >= 0.99,
# |h| >= 0.61 m, sigma_min >= 0.39. Shown for reference; each claim is judged against a twin.
scenario: ur5e_nonsingular
description: UR5e 6-DOF path far from every singularity
robot: ../../../robots/ur5e/ur5e.urdf
initial:
  q_deg: [0, -60, 90, -120, -90, 0]
trajectory:
  waypoints:
    - {duration_s: 2.5, frame: "0", delta_position_m: [0.08, -0.1, 0.06], delta_rotation_deg: [20, 10, -15]}
control:
  rate_hz: 1000
  gains: {kp_pos: 400, kv_pos: 40, kp_ori: 400, kv_ori: 40}
  friction_compensation: model # viscous + Coulomb from the controller's own model
strategy:
  name: svd_collapse           # generic (no puma_geometry needed); the bench sets each controller
duration_s: 4.0
seed: 1
imperfections:                 # the PUMA benches' realistic conditions, kept for comparability
  plant_friction: true         # viscous + Coulomb joint friction (sidecar: representative values)
  plant_stiction: true         # breakaway term the compensator does not model
  model_friction_error_pct: 20 # compensator's friction coefficients x U[0.8, 1.2], per seed
  model_mass_error_pct: 5      # controller model: link masses x U[0.95, 1.05], drawn per seed
  model_inertia_error_pct: 5   # ... and link inertias
  q_quantum_rad: 1.0e-4        # encoder resolution at the joint (coarser than a UR's: a stress)
  q_noise_std_rad: 2.0e-5      # electrical noise on q
  qd_estimator: encoder_difference  # q' from differenced encoder counts, filtered (docs/plant.md)
  control_delay_cycles: 0
