# Regression (issue 11): a key given twice in one map was taken silently (yaml-cpp keeps the
# first); now refused, naming both lines. Also a quoted number, refused as a string.
name: compact
gravity_mps2: [0, 0, -9.81]
reflected_motor_inertia: false
reflected_motor_inertia: true
joints:
  - &j {name: j1, alpha_deg: 0, a_m: 0, d_m: 0, range_deg: [-170, 170], torque_limit_Nm: "50",
        motor: &m {inertia_kgm2: 1.0e-4, gear_ratio: 10, gear_ratio: 20}, friction: &f {viscous_Nms_per_rad: 0, coulomb_pos_Nm: 0, coulomb_neg_Nm: 0}}
  - {name: j2, alpha_deg: -90, a_m: 0, d_m: 0.2, range_deg: &r [-90, 90], torque_limit_Nm: 50, motor: *m, friction: *f}
  - {name: j3, alpha_deg: 0, a_m: 0.4, d_m: 0, range_deg: *r, torque_limit_Nm: 50, motor: *m, friction: *f}
  - {name: j4, alpha_deg: 90, a_m: 0, d_m: 0.4, range_deg: [-1, 1], torque_limit_Nm: 1e-3, motor: *m, friction: *f}
  - *j
  - {name: j6, alpha_deg: 90, a_m: 0, d_m: 0, range_deg: *r, torque_limit_Nm: 5, motor: {inertia_kgm2: 0, gear_ratio: -1}, friction: *f}
links:
  - &l {name: l1, mass_kg: 1, com_m: [0, 0, 0], inertia_kgm2: [0.2, 0.3, 0.4, 0.01, -0.02, 0.03]}
  - *l
  - {name: l3, mass_kg: 0, com_m: [0, 0, 0], inertia_kgm2: [0.2, 0.3, 0.4, 0, 0, 0]}
  - {name: l4, mass_kg: 0.5, com_m: [0, 0, 0.1], inertia_kgm2: [0, 0, 0, 0, 0, 0]}
  - *l
  - *l
poses_deg: {home: [0, 0, 0, 0, 0, 0], home: [1, 2, 3, 4, 5, 6]}
