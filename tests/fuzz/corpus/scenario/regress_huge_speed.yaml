# Regression (fuzz_scenario): a 1e308 deg/s initial speed overflowed b(q, q').
scenario: huge_speed
robot: ../../robots/puma560/puma560.yaml
initial: {q_deg: [20, -30, 150, 0, -25, 0], qd_deg_s: [1e308, 0, 0, 0, 0, 0]}
trajectory: {waypoints: [{duration_s: 1, delta_position_m: [0.1, 0, 0]}]}
strategy: {name: osc_plain}
duration_s: 2
