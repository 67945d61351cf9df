# UR5e (robots/ur5e/ur5e.urdf + ur5e.sidecar.yaml; joint angles are UR's DH angles).
# det J = a2 a3 s3 s5 h, h = a2 c2 + a3 c23 + d5 s234 (a2 = -0.425, a3 = -0.3922, d5 = 0.0997 m);
# lost direction u: left singular vector of the smallest singular value of diag(I/L, I) J,
# L = 0.5 m, [v/L; w] of tool0 in {0}. Numbers below: IK of the path (tests/scenarios/
# test_ur5e_scenarios.cpp checks them).
# A path through the shoulder singularity h = 0 (the point where the axes of joints 5 and 6 meet
# lies in the plane of axes 1 and 2) that needs nothing along the lost direction. That point
# stays d4 = 0.133 m from z0 (the cylinder of radius d4 bounds the workspace from inside), and a
# straight line tangent to the cylinder stays outside it: tool0 moves 16 cm along -x0 at
# constant orientation, the wrist point in the plane y0 = -d4 tangent to the cylinder, passing
# over the base axis at 50 %. Along the path (IK) q1 = 0 and q2 + q3 + q4 = -90 deg stay
# constant and h runs from 0.08 to -0.08 m; at h = 0 the lost direction is mostly y0 (u = [0
# 0.98 0 0.2 0 0]) and the path has no part along it. q0: the IK with h = 0.08 m of the
# sidecar's shoulder_singular orientation.
scenario: ur5e_shoulder_feasible
description: UR5e feasible path through the shoulder singularity
robot: ../../../robots/ur5e/ur5e.urdf
initial:
  q_deg: [0, -68.991696167791, -78.859584723698, 57.851280891489, 90, 0]
trajectory:
  waypoints:
    - {duration_s: 3.0, frame: "0", delta_position_m: [-0.16, 0.0, 0.0]}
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
