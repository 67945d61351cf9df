# PUMA 560, Armstrong-Khatib-Burdick (AKB) model, Craig's modified DH convention.
# Source: Armstrong, Khatib & Burdick, ICRA 1986, as published in P. Corke's Robotics Toolbox for
# MATLAB, models/mdl_puma560akb.m; lengths and signs as in the paper (Table 1) and
# ../../docs/robot-description.md. Units are in the key names: m, kg, kg m^2, deg, N m, N m s/rad.
#
# Link transform: ^{i-1}T_i = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(q_i) Tz(d_i). No joint offsets.
# Control point of the task: the wrist centre (common origin of frames {4}, {5}, {6}).
name: puma560
gravity_mps2: [0.0, 0.0, -9.81]      # in frame {0}
reflected_motor_inertia: true         # add G^2 Jm to A(q); the plant simulates the rotors
# Drawing only (opspace run --visualize, opspace snapshot): the pedestal from the floor up to
# frame {0} (the shoulder height, about 0.67 m on the PUMA 560: approximate, not in the DH table).
# Links, joints and the wrist are drawn sized from the DH lengths below.
visual: {pedestal_height_m: 0.67}

joints:
  # range_deg: the real arm's ranges as given in P. Corke's Robotics Toolbox for MATLAB,
  # models/mdl_puma560.m, qlim (standard DH, from Wang & Chen, IEEE Trans. Robotics and
  # Automation 7(4), 1991): q1 [-160, 160], q2 [-45, 225], q3 [-225, 45], q4 [-110, 170],
  # q5 [-100, 100], q6 [-266, 266] deg, converted to AKB angles with
  # q_AKB = q_std + [180, 180, 180, 0, 0, 180] deg (checked numerically: same wrist centres within
  # 1.3 mm, the d4 difference 0.4331 / 0.4318 m; tests/scenarios). Written with the lower bound
  # in (-360, 360] so that the shipped poses read inside without a wrap: q2 [135, 405] as
  # [-225, 45]. Compare wrap-aware (q and q + 360 k are the same pose). q1 = 0 (AKB) is outside:
  # the shipped scenarios start at q1 = 90 deg, 70 deg from either limit (turning the arm about
  # z0 changes nothing in its dynamics: gravity is along z0). qz, qr, qstretch have q1 = 0.
  # The plant has no joint stops; ranges are used by the joint_limits potential and reported.
  # torque_limit_Nm: REPRESENTATIVE, widely repeated in PUMA 560 papers, origin not verified.
  # motor: AKB rotor inertia (motor side) and gear ratio (sign kept), reflected G^2 Jm.
  # friction: toolbox standard-DH file, joint side: viscous B G^2, Coulomb Tc |G| (+ / - dir).
  - name: waist
    alpha_deg: 0.0
    a_m: 0.0
    d_m: 0.0
    range_deg: [20.0, 340.0]
    torque_limit_Nm: 97.6
    motor: {inertia_kgm2: 291.0e-6, gear_ratio: -62.6111}
    friction: {viscous_Nms_per_rad: 5.80, coulomb_pos_Nm: 24.7, coulomb_neg_Nm: 27.2}
  - name: shoulder
    alpha_deg: -90.0
    a_m: 0.0
    d_m: 0.2435
    range_deg: [-225.0, 45.0]
    torque_limit_Nm: 186.4
    motor: {inertia_kgm2: 409.0e-6, gear_ratio: 107.815}
    friction: {viscous_Nms_per_rad: 9.50, coulomb_pos_Nm: 13.6, coulomb_neg_Nm: 7.7}
  - name: elbow
    alpha_deg: 0.0
    a_m: 0.4318
    d_m: -0.0934
    range_deg: [-45.0, 225.0]
    torque_limit_Nm: 89.4
    motor: {inertia_kgm2: 299.0e-6, gear_ratio: -53.7063}
    friction: {viscous_Nms_per_rad: 3.98, coulomb_pos_Nm: 7.1, coulomb_neg_Nm: 5.6}
  - name: wrist_roll
    alpha_deg: 90.0
    a_m: -0.0203
    d_m: 0.4331
    range_deg: [-110.0, 170.0]
    torque_limit_Nm: 24.2
    motor: {inertia_kgm2: 35.0e-6, gear_ratio: 76.0364}
    friction: {viscous_Nms_per_rad: 0.41, coulomb_pos_Nm: 0.85, coulomb_neg_Nm: 1.29}
  - name: wrist_bend
    alpha_deg: -90.0
    a_m: 0.0
    d_m: 0.0
    range_deg: [-100.0, 100.0]
    torque_limit_Nm: 20.1
    motor: {inertia_kgm2: 35.0e-6, gear_ratio: 71.923}
    friction: {viscous_Nms_per_rad: 0.43, coulomb_pos_Nm: 0.67, coulomb_neg_Nm: 1.04}
  - name: flange
    alpha_deg: 90.0
    a_m: 0.0
    d_m: 0.0
    range_deg: [-86.0, 446.0]
    torque_limit_Nm: 21.3
    motor: {inertia_kgm2: 35.0e-6, gear_ratio: 76.686}
    friction: {viscous_Nms_per_rad: 0.22, coulomb_pos_Nm: 0.30, coulomb_neg_Nm: 0.81}

links:
  # mass_kg; com_m in frame {i}; inertia_kgm2 about the centre of mass, axes of {i}:
  # [Ixx, Iyy, Izz, Ixy, Iyz, Ixz].
  # Link 1: AKB gives no mass and only Izz = 0.35 (about joint axis 1). Ixx = Iyy = 0.175 are
  # added so that the inertia satisfies the triangle inequality; on a fixed base they and the
  # mass have no effect.
  # Link 3: Izz = 0.066 as in the AKB file (the toolbox's standard-DH file implies 0.086; one of
  # the two is a transcription error).
  - {name: link1, mass_kg: 0.0,  com_m: [0.0, 0.0, 0.0],      inertia_kgm2: [0.175, 0.175, 0.35, 0, 0, 0]}
  - {name: link2, mass_kg: 17.4, com_m: [0.068, 0.006, -0.016], inertia_kgm2: [0.13, 0.524, 0.539, 0, 0, 0]}
  - {name: link3, mass_kg: 4.8,  com_m: [0.0, -0.070, 0.014],  inertia_kgm2: [0.066, 0.0125, 0.066, 0, 0, 0]}
  - {name: link4, mass_kg: 0.82, com_m: [0.0, 0.0, -0.019],    inertia_kgm2: [1.8e-3, 1.8e-3, 1.3e-3, 0, 0, 0]}
  - {name: link5, mass_kg: 0.34, com_m: [0.0, 0.0, 0.0],       inertia_kgm2: [0.3e-3, 0.3e-3, 0.4e-3, 0, 0, 0]}
  - {name: link6, mass_kg: 0.09, com_m: [0.0, 0.0, 0.032],     inertia_kgm2: [0.15e-3, 0.15e-3, 0.04e-3, 0, 0, 0]}

poses_deg:
  qz: [0, 0, 0, 0, 0, 0]        # L-shaped zero pose; q5 = 0: wrist lock. Outside ranges: q1.
  qr: [0, -90, 90, 0, 0, 0]     # ready, arm up; wrist lock. Outside ranges: q1.
  qstretch: [0, 0, 90, 0, 0, 0] # arm horizontal along x; wrist lock. Outside ranges: q1.
