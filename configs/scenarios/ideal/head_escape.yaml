# The ideal variant of ../head_escape.yaml: exact controller model, no noise, no friction.
base: ../head_escape.yaml
scenario: head_escape_ideal
imperfections: {}
