# A 24-run sweep for the shard and merge tests: 3 points x 2 scenarios x 2 controllers x 2 repeats.
# (small.yaml, 60 runs, is the Slurm test's: its 8 shards each need runs.)
sweep: shards
bench: bench_ideal.yaml
repeats: 2
seed: 3
design: grid
axes:
  imperfections.model_mass_error_pct: [0, 5, 10]
