# Regression (fuzz_scenario): the norm of a 1e308 deg rotation vector overflowed (a NaN target).
scenario: huge_rotation
robot: ../../robots/puma560/puma560.yaml
initial: {q_deg: [20, -30, 150, 0, -25, 0]}
trajectory: {waypoints: [{duration_s: 1, delta_rotation_deg: [1e308, 0, 0]}]}
strategy: {name: osc_plain}
duration_s: 2
