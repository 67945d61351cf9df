# The ideal variant of ../elbow_escape.yaml (same scenario name, so the bench report compares like with like):
# exact controller model, no noise, no friction.
base: elbow_escape.yaml
imperfections: {}
