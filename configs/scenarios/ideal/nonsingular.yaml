# The ideal variant of ../nonsingular.yaml: exact controller model, no noise, no friction.
base: ../nonsingular.yaml
scenario: nonsingular_ideal
imperfections: {}
