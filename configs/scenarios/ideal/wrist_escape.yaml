# The ideal variant of ../wrist_escape.yaml: exact controller model, no noise, no friction.
base: ../wrist_escape.yaml
scenario: wrist_escape_ideal
imperfections: {}
