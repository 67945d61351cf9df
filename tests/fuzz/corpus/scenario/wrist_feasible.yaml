# Paper figures A3/A4 (Section 7): a path through the wrist singularity q5 = 0 that needs no
# motion in the degenerate direction (rotation about x of {4}). The hand turns 50 deg about y of
# {4} (the joint-5 axis up to sign) from q5 = -25 deg, so the path crosses q5 = 0 half way, while
# the wrist centre moves 8 cm; the arm itself stays far from head and elbow lock.
scenario: wrist_feasible
description: feasible path through wrist lock q5 = 0 (paper A3/A4)
robot: ../../robots/puma560/puma560.yaml
initial:
  q_deg: [20, -30, 150, 0, -25, 0]
trajectory:
  waypoints:
    - {duration_s: 3.0, frame: "4", delta_position_m: [0.04, 0.05, 0.05], delta_rotation_deg: [0, 50, 0]}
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
