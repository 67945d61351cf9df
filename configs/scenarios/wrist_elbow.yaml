# Combined singularity (paper Section 4: singularities "can happen individually, or as a
# combination"): wrist lock (q5 = 0) and elbow lock (q3 = 92.6836 deg) at once. One segment of
# 2.5 s needs both lost directions at the same time: the wrist centre moves 8 cm toward the base
# along x of {B} while the hand turns 20 deg about x of {4}. A waypoint has one frame, so both are
# written in {1} (computed at the start pose, independent of q1): -0.08 x_B = [-0.074069,
# -0.013672, -0.026959] m and 20 deg x_4 = [5.952963, 0, -19.093513] deg. (The former version ran
# the two one after the other; bending the elbow turns q5 out of lock by 0.75 s, long before its
# rotation started, so the two were never needed at once.)
scenario: wrist_elbow
description: wrist and elbow lock at once, path along both lost directions at the same time
robot: ../../robots/puma560/puma560.yaml
initial:
  q_deg: [90, -20, 92.6836, 0, 0, 0]
trajectory:
  waypoints:
    - {duration_s: 2.5, frame: "1", delta_position_m: [-0.074069, -0.013672, -0.026959], delta_rotation_deg: [5.952963, 0.0, -19.093513]}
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
