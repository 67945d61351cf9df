# Null-space potentials: the real plugins of build/plugins, loaded by the host, and the shared
# maths of core potential_util. opspace_alloc_counter counts every operator new.
opspace_add_test(test_potentials
  SOURCES test_potential_util.cpp test_wrist_escape.cpp test_head_escape.cpp
          test_elbow_escape.cpp test_posture_limits.cpp test_joint_limits_wrap.cpp
  LIBS opspace_core opspace_alloc_counter)
add_dependencies(test_potentials opspace_wrist_escape opspace_head_escape opspace_elbow_escape
                 opspace_posture opspace_joint_limits)
