# The sweep tests' bench: the ideal wrist-lock scenario and its twin (exact model, no noise, no friction) x two
# controllers, 0.2 s runs (200 control cycles: cheap, and enough for every metric to be set).
bench: sweep_test
repeats: 1
seed: 1
scenarios:
  - ../../configs/scenarios/ideal/wrist_feasible_twin.yaml
  - ../../configs/scenarios/ideal/wrist_feasible.yaml
controllers:
  - label: osc_plain
    strategy: {name: osc_plain}
  - label: row_collapse
    strategy: {name: row_collapse, params: {blend: false}}
    potentials: [{name: wrist_escape}, {name: head_escape}, {name: elbow_escape}]
overrides: {duration_s: 0.2}
claims_from: ../../configs/bench/paper.yaml  # the report judges feasible_wrist, plain_osc_fails
