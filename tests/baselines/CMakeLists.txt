# Baseline strategies (dls, joint_fallback) and the closed-form PUMA IK. The plugins are the real
# libraries of build/plugins, loaded by the host; opspace_alloc_counter counts every operator new.
opspace_add_test(test_baselines
  SOURCES test_puma_ik.cpp test_dls.cpp test_joint_fallback.cpp
  LIBS opspace_core opspace_alloc_counter)
add_dependencies(test_baselines opspace_osc_plain opspace_dls opspace_joint_fallback)
