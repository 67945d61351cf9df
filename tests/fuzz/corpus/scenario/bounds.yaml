# Every bounded value at its bound (scenario.cpp): accepted, with finite targets and model terms.
scenario: bounds
robot: ../../robots/puma560/puma560.yaml
initial: {q_deg: [1e300, -30, 150, 0, -25, 0], qd_deg_s: [1e4, -1e4, 1e4, -1e4, 1e4, -1e4]}
trajectory:
  restart_min_duration_s: 1e-3
  waypoints:
    - {duration_s: 1e4, position_m: [100, -100, 100]}
    - {duration_s: 1e-3, frame: "B", delta_position_m: [-100, 100, -100], delta_rotation_deg: [1e4, -1e4, 1e4]}
    - {duration_s: 1, q_rad: [-1e300, 0, 0, 0, 0, 0]}
control: {rate_hz: 100}
strategy: {name: osc_plain}
duration_s: 1e4
seed: 9223372036854775807
imperfections: {model_mass_error_pct: 90, model_inertia_error_pct: 90}
