# The paper's wrist-lock claim (configs/bench/paper.yaml `claims:` feasible_wrist: the row
# collapse tracks a path through wrist lock as well as the same path away from it, paired by
# seed) as a function of the realistic bench's imperfections.
# Each axis spans the issue's range around the bench's own value (paper.yaml: 5 % mass error,
# 20 % friction-compensation error, 2e-5 rad noise): mass error 0-20 % (the range users ask
# about), friction-coefficient error 0-40 % (0 to twice the bench's), q noise from the bench's
# 2e-5 rad to 2e-4 rad (twice the 1e-4 rad encoder quantum: noise above the resolution).
# 2 x 2 x 2 points x 2 scenarios x 1 controller x 10 seeds = 160 runs of 4 s. Measured here:
# 1882 s of CPU in all (about 12 s of one core per realistic 4 s run: stiction, encoder
# differencing), so about 16 min on 2 free cores (72 min on this shared VM); add osc_plain
# (claim plain_osc_fails) to `controllers` for 320 runs.
# Every other key is the realistic bench's (friction with stiction, compensated).
sweep: paper_robustness
description: Wrist-lock claims against inertial model error, friction-compensation error and sensor noise
bench: ../bench/paper.yaml
scenarios: [wrist_feasible, wrist_feasible_twin]
controllers: [row_collapse]
repeats: 10
seed: 1
design: grid
axes:
  imperfections.model_mass_error_pct: [0, 20]
  imperfections.model_friction_error_pct: [0, 40]
  imperfections.q_noise_std_rad: [2.0e-5, 2.0e-4]
