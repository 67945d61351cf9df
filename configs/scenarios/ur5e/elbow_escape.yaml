# UR5e (robots/ur5e/ur5e.urdf + ur5e.sidecar.yaml; joint angles are UR's DH angles).
# det J = a2 a3 s3 s5 h, h = a2 c2 + a3 c23 + d5 s234 (a2 = -0.425, a3 = -0.3922, d5 = 0.0997 m);
# lost direction u: left singular vector of the smallest singular value of diag(I/L, I) J,
# L = 0.5 m, [v/L; w] of tool0 in {0}. Numbers below: IK of the path (tests/scenarios/
# test_ur5e_scenarios.cpp checks them).
# Start at the elbow singularity (the sidecar's elbow_singular pose: q3 = 0, arm stretched) with
# a path along the lost direction in the sense the arm can take: inward (stretched, it cannot
# reach further out). The path is u at q0 (u = [-0.855 -0.141 0.493 -0.028 0.072 0]) times
# -0.2: tool0 10 cm toward the shoulder, mostly along the arm, and the matching 0.9 deg turn.
scenario: ur5e_elbow_escape
description: UR5e escape from the elbow singularity inward along the lost direction
robot: ../../../robots/ur5e/ur5e.urdf
initial:
  q_deg: [0, -30, 0, -60, 90, 0]
trajectory:
  waypoints:
    - {duration_s: 2.5, frame: "0", delta_position_m: [0.085730712636, 0.014153676124, -0.049496650018], delta_rotation_deg: [0.323080849139, -0.82596747121, 0.0]}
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
