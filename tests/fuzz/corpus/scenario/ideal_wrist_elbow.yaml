# The ideal variant of ../wrist_elbow.yaml (same scenario name, so the bench report compares like with like):
# exact controller model, no noise, no friction.
base: wrist_elbow.yaml
imperfections: {}
