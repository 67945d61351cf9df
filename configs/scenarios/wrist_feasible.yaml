# Paper figures A3/A4 (Section 7): a path through the wrist singularity q5 = 0 that needs no
# motion in the degenerate direction (rotation about x of {4}). At q4 = 0 the joint-5 axis, y of
# {4}, is also the axis z2 = z3 of joints 2 and 3, so the path stays in the arm plane: the wrist
# centre moves 4 cm along x and 5 cm along z of {4} (both normal to z2: joints 2 and 3 alone, no
# joint 1) and the hand turns 50 deg about y of {4}. Along the reference path q1, q4 and q6 stay
# constant (q5 absorbs the turn of q2 + q3), so the commanded angular velocity is along y of
# {4} and has no component along x of {4} anywhere (tests/scenarios). q5 runs from -25 deg to
# +24 deg (IK of the path) and crosses 0 at about 45 % of it; the arm stays far from head and
# elbow lock (|head_m| >= 0.76 m, |elbow_m| >= 0.33 m).
scenario: wrist_feasible
description: feasible path through wrist lock q5 = 0 (paper A3/A4)
robot: ../../robots/puma560/puma560.yaml
initial:
  q_deg: [90, -30, 150, 0, -25, 0]
trajectory:
  waypoints:
    - {duration_s: 3.0, frame: "4", delta_position_m: [0.04, 0.0, 0.05], delta_rotation_deg: [0, 50, 0]}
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
