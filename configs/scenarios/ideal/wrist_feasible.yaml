# The ideal variant of ../wrist_feasible.yaml: exact controller model, no noise, no friction.
base: ../wrist_feasible.yaml
scenario: wrist_feasible_ideal
imperfections: {}
