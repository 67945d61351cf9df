# UR5e (robots/ur5e/ur5e.urdf + ur5e.sidecar.yaml; joint angles are UR's DH angles).
# det J = a2 a3 s3 s5 h, h = a2 c2 + a3 c23 + d5 s234 (a2 = -0.425, a3 = -0.3922, d5 = 0.0997 m);
# lost direction u: left singular vector of the smallest singular value of diag(I/L, I) J,
# L = 0.5 m, [v/L; w] of tool0 in {0}. Numbers below: IK of the path (tests/scenarios/
# test_ur5e_scenarios.cpp checks them).
# Start at the wrist singularity (q5 = 0, the joint-5 axis vertical as in wrist_feasible.yaml,
# q1 = 0) with a path along the lost direction: the hand turns 30 deg about x0, the horizontal
# axis of the arm plane (u = [0 0 0 1 0 0] at the start), tool0 fixed.
scenario: ur5e_wrist_escape
description: UR5e escape from the wrist singularity along the lost rotation
robot: ../../../robots/ur5e/ur5e.urdf
initial:
  q_deg: [0, -60, 90, -30, 0, 0]
trajectory:
  waypoints:
    - {duration_s: 2.5, frame: "0", delta_rotation_deg: [30, 0, 0]}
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
