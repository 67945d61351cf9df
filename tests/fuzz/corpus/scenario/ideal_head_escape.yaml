# The ideal variant of ../head_escape.yaml (same scenario name, so the bench report compares like with like):
# exact controller model, no noise, no friction.
base: head_escape.yaml
imperfections: {}
