# The ideal variant of ../nonsingular.yaml (same scenario name, so the bench report compares like with like):
# exact controller model, no noise, no friction.
base: nonsingular.yaml
imperfections: {}
