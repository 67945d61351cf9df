# The ideal variant of ../wrist_elbow.yaml: exact controller model, no noise, no friction.
base: ../wrist_elbow.yaml
scenario: wrist_elbow_ideal
imperfections: {}
