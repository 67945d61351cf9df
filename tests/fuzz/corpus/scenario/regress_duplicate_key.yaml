# Regression (issue 11): a key given twice in one map (top level, flow map, plugin parameters)
# was taken silently; a quoted number was read as a number.
scenario: limits
robot: ../../robots/puma560/puma560.yaml
initial: {q_deg: [20, -30, 150, 0, -25, 0]}
trajectory: {waypoints: [{duration_s: 1, delta_position_m: [0.1, 0, 0], duration_s: 2}]}
strategy: {name: osc_plain, params: {rcond_min: "0.001", rcond_min: 0.002}}
control: {rate_hz: 500, rate_hz: 1000}
duration_s: 1
duration_s: '1'
seed: 18446744073709551615
