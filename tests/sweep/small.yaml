# The Slurm test's 60-run sweep (test_slurm.py): 3 points x 2 scenarios x 2 controllers x 5 repeats.
sweep: small
bench: bench_ideal.yaml
repeats: 5
seed: 3
design: grid
axes:
  imperfections.model_mass_error_pct: [0, 5, 10]
