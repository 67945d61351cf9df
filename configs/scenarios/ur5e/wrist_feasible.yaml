# UR5e (robots/ur5e/ur5e.urdf + ur5e.sidecar.yaml; joint angles are UR's DH angles).
# det J = a2 a3 s3 s5 h, h = a2 c2 + a3 c23 + d5 s234 (a2 = -0.425, a3 = -0.3922, d5 = 0.0997 m);
# lost direction u: left singular vector of the smallest singular value of diag(I/L, I) J,
# L = 0.5 m, [v/L; w] of tool0 in {0}. Numbers below: IK of the path (tests/scenarios/
# test_ur5e_scenarios.cpp checks them).
# A path through the wrist singularity s5 = 0 that needs nothing along the lost direction. With
# q2 + q3 + q4 = 0 the joint-5 axis is vertical; tool0 moves 40 cm along -y0 at constant
# orientation. Along the path (IK) q2 + q3 + q4 = 0, q6 = 0 and q5 - q1 = 0 stay constant (turning q1
# and q5 oppositely about parallel vertical axes only translates the hand), so where q5 = 0 (axes
# 4 and 6 parallel, q1 = 0) the lost direction is the rotation about the horizontal x0 in the
# arm plane, u = [0 0 0 1 0 0], which a pure translation never needs. q5 runs from -20 to
# +19.1 deg and crosses 0 at 50 % of the path; |s3| >= 0.94, |h| >= 0.55 m.
scenario: ur5e_wrist_feasible
description: UR5e feasible path through the wrist singularity s5 = 0
robot: ../../../robots/ur5e/ur5e.urdf
initial:
  q_deg: [-20, -60, 90, -30, -20, 0]
trajectory:
  waypoints:
    - {duration_s: 3.0, frame: "0", delta_position_m: [0.0, -0.4, 0.0]}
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
