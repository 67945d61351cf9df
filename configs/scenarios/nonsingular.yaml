# Paper figures A1/A2: a 6-DOF path far from every singularity. Start: elbow bent
# (|d4 C3 - a3 S3| = 0.36 m), wrist bent (q5 = -45 deg), wrist centre 0.76 m from the z0 axis
# (head-lock measure 0.76 m). The path moves the wrist centre 15 cm along a diagonal and turns the
# hand 30 deg, then comes back part of the way; written in {1} (the former {0} values at q1 = 20
# deg turned by -20 deg about z, so that the path relative to the arm is unchanged at q1 = 90).
# It is shown for reference; each singular scenario's claim is judged against its own twin.
scenario: nonsingular
description: 6-DOF path far from every singularity (paper A1/A2)
robot: ../../robots/puma560/puma560.yaml
initial:
  q_deg: [90, -30, 150, 10, -45, 20]
trajectory:
  waypoints:
    - {duration_s: 2.0, frame: "1", delta_position_m: [0.066608, -0.109377, 0.08], delta_rotation_deg: [20.935792, 13.66355, -15.0]}
    - {duration_s: 1.5, frame: "1", delta_position_m: [-0.029884, 0.064086, -0.03], delta_rotation_deg: [-9.396926, 3.420201, 10.0]}
control:
  rate_hz: 1000
  gains: {kp_pos: 400, kv_pos: 40, kp_ori: 400, kv_ori: 40}
  friction_compensation: model # viscous + Coulomb from the controller's own model (an assumption:
                               # the paper does not say how its platform treated friction)
strategy:
  name: osc_plain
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
