# Section 7.2 (type 2), no figure in the paper: start at head lock, the wrist centre above the
# shoulder (a2 C2 + a3 C23 + d4 S23 = 0 at q2 = -60 deg, q3 = 32.8189 deg; with the shoulder
# offset the wrist centre stays 0.15 m from the z0 axis), with a path along the degenerate
# direction y of {1} (6 cm). A null-space torque on joint 1 turns the degenerate direction away.
scenario: head_escape
description: escape from head lock along y of {1} (paper Section 7.2)
robot: ../../robots/puma560/puma560.yaml
initial:
  q_deg: [90, -60, 32.8189376, 0, -45, 0]
trajectory:
  waypoints:
    - {duration_s: 2.5, frame: "1", delta_position_m: [0.0, 0.06, 0.0]}
control:
  rate_hz: 1000
  gains: {kp_pos: 400, kv_pos: 40, kp_ori: 400, kv_ori: 40}
  friction_compensation: model # viscous + Coulomb from the controller's own model (an assumption:
                               # the paper does not say how its platform treated friction)
strategy:
  name: row_collapse
potentials:
  - {name: wrist_escape}
  - {name: head_escape}
  - {name: elbow_escape}
duration_s: 4.0
seed: 1
imperfections:                 # realistic default conditions (the paper ran a real PUMA)
  plant_friction: true         # viscous + Coulomb joint friction (robot file)
  plant_stiction: true         # breakaway term the compensator does not model
  model_friction_error_pct: 20 # compensator's friction coefficients x U[0.8, 1.2], per seed
  model_mass_error_pct: 5      # controller model: link masses x U[0.95, 1.05], drawn per seed
  model_inertia_error_pct: 5   # ... and link inertias
  q_quantum_rad: 1.0e-4        # encoder resolution at the joint (about 1000 counts/rev x gear)
  q_noise_std_rad: 2.0e-5      # electrical noise on q
  qd_estimator: encoder_difference  # q' from differenced encoder counts, filtered (docs/plant.md)
  control_delay_cycles: 0
