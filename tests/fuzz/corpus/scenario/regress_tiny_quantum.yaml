# Regression (issue 11): q_quantum_rad 5e-324 made q / quantum infinite.
scenario: limits
robot: ../../robots/puma560/puma560.yaml
initial: {q_deg: [20, -30, 150, 0, -25, 0]}
trajectory: {waypoints: [{duration_s: 1, q_deg: [0, 0, 0, 0, 0, 0]}]}
strategy: {name: osc_plain}
duration_s: 1
imperfections: {q_quantum_rad: 5e-324, plant_friction: "true", control_delay_cycles: !!str 1}
