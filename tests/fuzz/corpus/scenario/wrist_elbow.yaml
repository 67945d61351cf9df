# Combined singularity (paper Section 4: singularities "can happen individually, or as a
# combination"): wrist lock (q5 = 0) and elbow lock (q3 = 92.6836 deg) at once. The path moves
# the wrist centre 8 cm toward the base along x of {B} and turns the hand 20 deg about x of {4}:
# both lost directions are needed.
scenario: wrist_elbow
description: wrist and elbow lock at once, path along both lost directions
robot: ../../robots/puma560/puma560.yaml
initial:
  q_deg: [20, -20, 92.6836, 0, 0, 0]
trajectory:
  waypoints:
    - {duration_s: 2.5, frame: "B", delta_position_m: [-0.08, 0.0, 0.0]}
    - {duration_s: 0.5, frame: "4", delta_rotation_deg: [20, 0, 0]}
control:
  rate_hz: 1000
  gains: {kp_pos: 400, kv_pos: 40, kp_ori: 400, kv_ori: 40}
strategy:
  name: row_collapse
potentials:
  - {name: wrist_escape}
  - {name: head_escape}
  - {name: elbow_escape}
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
