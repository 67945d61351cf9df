# The closed-form PUMA IK. The baseline strategies' own tests (dls, joint_fallback) are next to
# them (plugins/<name>/test_<name>.cpp) and share baseline_fixture.hpp.
opspace_add_test(test_baselines SOURCES test_puma_ik.cpp LIBS opspace_config opspace_alloc_counter)
