# Paper figures A1/A2: a 6-DOF path far from every singularity (the baseline the singular runs
# are compared with). Start: elbow bent (|d4 C3 - a3 S3| = 0.36 m), wrist bent (q5 = -45 deg),
# wrist centre 0.76 m from the z0 axis (head-lock measure 0.76 m). The path moves the wrist
# centre 15 cm along a diagonal and turns the hand 30 deg, then comes back part of the way.
scenario: nonsingular
description: 6-DOF path far from every singularity (paper A1/A2)
robot: ../../robots/puma560/puma560.yaml
initial:
  q_deg: [20, -30, 150, 10, -45, 20]
trajectory:
  waypoints:
    - {duration_s: 2.0, delta_position_m: [0.10, -0.08, 0.08], delta_rotation_deg: [15, 20, -15]}
    - {duration_s: 1.5, delta_position_m: [-0.05, 0.05, -0.03], delta_rotation_deg: [-10, 0, 10]}
control:
  rate_hz: 1000
  gains: {kp_pos: 400, kv_pos: 40, kp_ori: 400, kv_ori: 40}
strategy:
  name: osc_plain
duration_s: 4.0
seed: 1
imperfections:                 # realistic default conditions (the paper ran a real PUMA)
  plant_friction: true         # viscous + Coulomb joint friction, not modelled by the controller
  model_mass_error_pct: 5      # controller model: link masses x U[0.95, 1.05], drawn per seed
  model_inertia_error_pct: 5   # ... and link inertias
  q_quantum_rad: 1.0e-4        # encoder resolution at the joint (about 1000 counts/rev x gear)
  q_noise_std_rad: 2.0e-5      # electrical noise on q
  qd_noise_std_rad_s: 2.0e-3   # noise of the speed estimate
  control_delay_cycles: 0
