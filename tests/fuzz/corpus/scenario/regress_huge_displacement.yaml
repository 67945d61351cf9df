# Regression (fuzz_scenario): two 1e308 m displacements summed to an infinite target.
scenario: huge_displacement
robot: ../../robots/puma560/puma560.yaml
initial: {q_deg: [20, -30, 150, 0, -25, 0]}
trajectory: {waypoints: [{duration_s: 1, delta_position_m: [1e308, 0, 0]}, {duration_s: 1, delta_position_m: [1e308, 0, 0]}]}
strategy: {name: osc_plain}
duration_s: 2
