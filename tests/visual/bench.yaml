# The visual tests' bench: one scenario through wrist lock, its own controller and plain OSC,
# long enough for the host detector to fire (the bench's second picture).
bench: visual
repeats: 1
seed: 1
scenarios:
  - ../../configs/scenarios/wrist_feasible.yaml
controllers:
  - label: osc_plain
    strategy: {name: osc_plain}
  - label: row_collapse
    strategy: {name: row_collapse, params: {blend: false}}
    potentials: [{name: wrist_escape}, {name: head_escape}, {name: elbow_escape}]
overrides: {duration_s: 2.0}
