# Accepted: every key of a scenario at least once, anchors and aliases, each frame.
scenario: all_keys
description: "every key, quoted"
robot: ../../robots/puma560/puma560.yaml
initial: {pose: qr, qd_rad_s: [0.1, 0, 0, 0, 0, -0.1]}
trajectory:
  restart_min_duration_s: 0.25
  waypoints:
    - {duration_s: 0.5, q_rad: [0, -1.2, 1.5, 0, 0.3, 0]}
    - &w {duration_s: 0.5, frame: "1", delta_position_m: [0, 0.02, 0]}
    - {duration_s: 0.5, frame: "B", delta_position_m: [-0.02, 0, 0]}
    - {duration_s: 0.5, frame: "4", delta_rotation_deg: [10, 0, 0]}
    - {duration_s: 0.5, frame: "6", position_m: [0.4, 0.1, 0.5], delta_rotation_deg: [0, 0, -10]}
    - *w
control:
  rate_hz: 500
  gains: &g {kp_pos: 100, kv_pos: 20, kp_ori: 100, kv_ori: 20}
  null_space_compensation: task_only
strategy: {name: row_collapse, params: {blend: true}}
potentials:
  - {name: wrist_escape, params: {gain: 2.0}}
  - {name: posture}
  - name: joint_limits
    params: ~
plugin_dirs: [../../plugins, .]  # folders that exist (parsed as in configs/scenarios)
duration_s: 3.0
seed: 42
imperfections:
  plant_friction: false
  model_mass_error_pct: 10
  model_inertia_error_pct: 20
  q_noise_std_rad: 1.0e-5
  q_quantum_rad: 1.0e-4
  qd_noise_std_rad_s: 1.0e-3
  control_delay_cycles: 2
plant: {rotor_mount: parent, integrator_accuracy: 1.0e-5}
safety: {fallback_kd_per_s: 10, compute_budget_us: 500}
