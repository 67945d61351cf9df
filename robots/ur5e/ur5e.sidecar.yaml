# Sidecar of ur5e.urdf (docs/robots.md): what URDF has no place for. Units in the key names
# (kg m^2, N m, N m s/rad, deg, m/s^2). The URDF holds the kinematics, masses, centres of mass,
# inertia tensors, ranges and torque limits, each with its source.
#
# Joint zeros: the URDF's joint angles are UR's DH angles theta_i (and the controller's joint
# angles) with no offsets, so poses_deg below and every q_deg of a scenario are in UR's zeros.
name: ur5e
chain: {base_link: base_link, tip_link: tool0}   # tool0: the flange centre, on joint 6's axis
gravity_mps2: [0, 0, -9.81]       # in base_link: the arm mounted on a floor or table, z up
reflected_motor_inertia: true     # add G^2 Jm to A(q); the plant simulates the rotors
visual: {pedestal_height_m: 0.0}  # drawing only: base_link is the mounting face

# motor and friction are REPRESENTATIVE: Universal Robots publishes neither.
# - gear_ratio 101: UR joints are harmonic drives; a ratio of 101 is widely reported for them
#   (not confirmed by UR). Sign +: motor and joint turn the same way (an assumption).
# - inertia_kgm2 (rotor plus wave generator, motor side): of the order of frameless motors sized
#   for each joint's peak torque through 101:1 (150 N m -> 1.5 N m, 28 N m -> 0.28 N m):
#   5e-5 kg m^2 for the size-3 joints (base, shoulder, elbow), 1e-5 kg m^2 for the size-1 wrists.
#   Reflected G^2 Jm = 0.51 and 0.10 kg m^2. For comparison, MuJoCo Menagerie's UR5e
#   (google-deepmind/mujoco_menagerie universal_robots_ur5e/ur5e.xml) uses an armature of
#   0.1 kg m^2 on every joint. The reflected inertia matters: wrist_3 alone has 2.6e-4 kg m^2
#   about its axis, and a joint damping above about 2 I / dt (0.5 N m s/rad for it, at dt =
#   1 ms) is unstable under a 1 ms zero-order hold; with G^2 Jm the bound is 200 N m s/rad.
# - friction (joint side): small, chosen as Coulomb about 1.4 % of the joint's torque limit
#   (2.0 N m and 0.4 N m) and a viscous term giving the same torque at 4 rad/s (0.5 and
#   0.1 N m s/rad); acts only when a scenario turns plant friction on.
joints:
  shoulder_pan_joint:
    motor: {inertia_kgm2: 5.0e-5, gear_ratio: 101}
    friction: {viscous_Nms_per_rad: 0.5, coulomb_pos_Nm: 2.0, coulomb_neg_Nm: 2.0}
  shoulder_lift_joint:
    motor: {inertia_kgm2: 5.0e-5, gear_ratio: 101}
    friction: {viscous_Nms_per_rad: 0.5, coulomb_pos_Nm: 2.0, coulomb_neg_Nm: 2.0}
  elbow_joint:
    motor: {inertia_kgm2: 5.0e-5, gear_ratio: 101}
    friction: {viscous_Nms_per_rad: 0.5, coulomb_pos_Nm: 2.0, coulomb_neg_Nm: 2.0}
  wrist_1_joint:
    motor: {inertia_kgm2: 1.0e-5, gear_ratio: 101}
    friction: {viscous_Nms_per_rad: 0.1, coulomb_pos_Nm: 0.4, coulomb_neg_Nm: 0.4}
  wrist_2_joint:
    motor: {inertia_kgm2: 1.0e-5, gear_ratio: 101}
    friction: {viscous_Nms_per_rad: 0.1, coulomb_pos_Nm: 0.4, coulomb_neg_Nm: 0.4}
  wrist_3_joint:
    motor: {inertia_kgm2: 1.0e-5, gear_ratio: 101}
    friction: {viscous_Nms_per_rad: 0.1, coulomb_pos_Nm: 0.4, coulomb_neg_Nm: 0.4}

# Named poses, UR's DH joint angles in degrees. Singularities (det J = a2 a3 s3 s5 (a2 c2 +
# a3 c23 + d5 s234), checked against the URDF's Jacobian in tests/robots/test_robot_files.py):
# wrist s5 = 0; elbow s3 = 0; shoulder a2 c2 + a3 c23 + d5 s234 = 0 (the point where the axes of
# joints 5 and 6 meet lies in the plane of axes 1 and 2).
poses_deg:
  # ur_description's initial_positions (arm straight up): singular three times (s3 = 0, s5 = 0,
  # and the shoulder factor is 0: c2 = c23 = s234 = 0).
  home: [0, -90, 0, -90, 0, 0]
  # Away from all three: |s3| = 1, |s5| = 1, shoulder factor -0.652 m.
  ready: [0, -60, 90, -120, -90, 0]
  # q5 = 0: axes 4 and 6 parallel. |s3| = 1, shoulder factor -0.652 m.
  wrist_singular: [0, -60, 90, -120, 0, 0]
  # q3 = 0: arm stretched. |s5| = 1, shoulder factor -0.807 m.
  elbow_singular: [0, -30, 0, -60, 90, 0]
  # q2 = -60, q2 + q3 + q4 = -90, q3 solved from a2 c2 + a3 c23 + d5 s234 = 0 (the wrist
  # brought back over the base): factor below 1e-15 m; |s3| = 0.99, |s5| = 1.
  shoulder_singular: [0, -60, -82.75193437422523, 52.75193437422522, 90, 0]
