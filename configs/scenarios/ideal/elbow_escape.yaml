# The ideal variant of ../elbow_escape.yaml: exact controller model, no noise, no friction.
base: ../elbow_escape.yaml
scenario: elbow_escape_ideal
imperfections: {}
