# Regression (fuzz_scenario): duration_s 1e-300 passed; T^2 underflowed and the target's
# acceleration at t = 0 was 0 / 0.
scenario: tiny
robot: ../../robots/puma560/puma560.yaml
initial: {q_deg: [20, -30, 150, 0, -25, 0]}
trajectory: {waypoints: [{duration_s: 1e-300, delta_position_m: [0.1, 0, 0]}]}
strategy: {name: osc_plain}
duration_s: 1
