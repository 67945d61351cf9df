# UR5e (robots/ur5e/ur5e.urdf + ur5e.sidecar.yaml; joint angles are UR's DH angles).
# det J = a2 a3 s3 s5 h, h = a2 c2 + a3 c23 + d5 s234 (a2 = -0.425, a3 = -0.3922, d5 = 0.0997 m);
# lost direction u: left singular vector of the smallest singular value of diag(I/L, I) J,
# L = 0.5 m, [v/L; w] of tool0 in {0}. Numbers below: IK of the path (tests/scenarios/
# test_ur5e_scenarios.cpp checks them).
# A path through the elbow singularity s3 = 0 (arm stretched) that needs nothing along the lost
# direction. The stretch bounds the workspace from outside, so a path crosses it only where it
# touches that boundary from inside: at the middle pose q* = [0, -30, 0, 135, 90, 0] the
# in-plane offset from the joint-4 axis to tool0 (d5 z5 + d6 z6, 0.141 m) points back along the
# arm, and turning the hand 40 deg about y0 (the normal of the arm plane) with tool0 fixed moves
# the joint-4 axis on a circle of radius 0.141 m about tool0 that touches the reach circle
# (|a2| + |a3| about the shoulder axis) from inside at q*. q0 is the IK of the start pose (the
# hand turned -20 deg from q*): q3 runs from 15.1 to -15.1 deg and crosses 0 at 50 %; the
# path's twin there is J q' of that joint motion, so it has no part along u (u at q* =
# [-0.85 -0.19 0.49 0.04 0 0.01]: no rotation about y0). The wrist folds back beside the
# forearm (wrist 1 is d4 = 0.133 m to its side); UR's joint ranges allow it.
scenario: ur5e_elbow_feasible
description: UR5e feasible path through the elbow singularity s3 = 0
robot: ../../../robots/ur5e/ur5e.urdf
initial:
  q_deg: [0, -33.842216841384, 15.116025099677, 143.726191741707, 90, 0]
trajectory:
  waypoints:
    - {duration_s: 3.0, frame: "0", delta_rotation_deg: [0, 40, 0]}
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
