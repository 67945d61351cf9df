# UR5e (robots/ur5e/ur5e.urdf + ur5e.sidecar.yaml; joint angles are UR's DH angles).
# det J = a2 a3 s3 s5 h, h = a2 c2 + a3 c23 + d5 s234 (a2 = -0.425, a3 = -0.3922, d5 = 0.0997 m);
# lost direction u: left singular vector of the smallest singular value of diag(I/L, I) J,
# L = 0.5 m, [v/L; w] of tool0 in {0}. Numbers below: IK of the path (tests/scenarios/
# test_ur5e_scenarios.cpp checks them).
# Start at the shoulder singularity (the sidecar's shoulder_singular pose, h = 0: the wrist point
# over the base, y0 = -d4) with a path along the lost direction in the only sense the arm can take:
# outward (-y0, away from z0: the point never comes nearer to z0 than d4). The path is u at q0
# (u = [0 0.981 0 0.195 0 0]) times -0.122: tool0 6 cm along -y0 and the matching 1.37 deg
# turn about x0.
scenario: ur5e_shoulder_escape
description: UR5e escape from the shoulder singularity outward along the lost direction
robot: ../../../robots/ur5e/ur5e.urdf
initial:
  q_deg: [0, -60, -82.75193437422523, 52.75193437422522, 90, 0]
trajectory:
  waypoints:
    - {duration_s: 2.5, frame: "0", delta_position_m: [0.0, -0.06, 0.0], delta_rotation_deg: [-1.369598313481, 0.0, 0.0]}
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
