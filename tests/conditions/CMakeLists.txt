# The conditions of a real PUMA controller (issue 12, section 3): friction compensation, the
# speed estimate, an arm at rest under over-compensation; closed-loop escapes from sampled start
# poses and a rest inside the wrist region (test_escapes, ideal conditions).
opspace_add_test(test_conditions SOURCES test_friction_compensation.cpp test_sensors.cpp
                 LIBS opspace_runner opspace_alloc_counter)
target_include_directories(test_conditions PRIVATE ${CMAKE_SOURCE_DIR}/apps/runner/src)
opspace_add_test(test_escapes SOURCES test_escapes.cpp LIBS opspace_runner)
add_dependencies(test_escapes opspace_row_collapse opspace_wrist_escape opspace_head_escape
                 opspace_elbow_escape)
# Left out of the ASan suite (scripts/test-asan): convergence from six sampled start poses per
# lock, a whole closed-loop run each (about 3 min of ASan test time). Escapes.RestInsideTheWristRegion*
# runs the same scenario (row_collapse and the three escapes as plugins) under ASan.
opspace_asan_skip("numerical property of sampled escapes" TESTS
                  Escapes.WristLockBothSenses Escapes.HeadLockOutward Escapes.ElbowLockInward)
