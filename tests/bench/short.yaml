# A short bench for the tests: 2 scenarios x 2 controllers x 2 repeats, 0.3 s each.
bench: short
repeats: 2
seed: 1
scenarios:
  - ../../configs/scenarios/nonsingular.yaml
  - ../../configs/scenarios/wrist_feasible.yaml
controllers:
  - label: osc_plain
    strategy: {name: osc_plain}
  - label: row_collapse
    strategy: {name: row_collapse, params: {blend: false}}
    potentials: [{name: wrist_escape}, {name: head_escape}, {name: elbow_escape}]
overrides: {duration_s: 0.3}
