# A bench with a bad entry: osc_plain has no parameter 'nope'. Must fail before any run.
bench: bad_param
repeats: 1
scenarios:
  - ../../configs/scenarios/nonsingular.yaml
controllers:
  - label: osc_plain
    strategy: {name: osc_plain}
  - label: bad
    strategy: {name: osc_plain, params: {nope: 1}}
overrides: {duration_s: 0.3}
