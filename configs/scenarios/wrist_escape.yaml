# Paper figures A5/A6 (Section 7.2, type 2): start at wrist lock (q5 = 0) with a path that needs
# rotation about x of {4}, the degenerate direction: 30 deg about x4 in 2.5 s. The paper turns
# joint 4 with a null-space torque (its Fig. 4) so that the YZ plane of {4} leaves the path, at the
# price of a large initial orientation error; the wrist_escape potential does that here.
scenario: wrist_escape
description: escape from wrist lock along the degenerate rotation (paper A5/A6)
robot: ../../robots/puma560/puma560.yaml
initial:
  q_deg: [90, -30, 150, 0, 0, 0]
trajectory:
  waypoints:
    - {duration_s: 2.5, frame: "4", delta_rotation_deg: [30, 0, 0]}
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
