# opspace_puma: what is PUMA-specific (eq. 6 measures, degenerate directions, closed-form IK,
# the singularity detector), on opspace_math.
opspace_add_layer(puma PUBLIC_LIBS opspace_math)
