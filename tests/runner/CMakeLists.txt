opspace_add_test(test_osc SOURCES test_osc.cpp LIBS opspace_plant opspace_config opspace_alloc_counter)
opspace_add_test(test_closed_loop SOURCES test_closed_loop.cpp
                 LIBS opspace_runner opspace_alloc_counter)
add_dependencies(test_closed_loop opspace_osc_plain opspace_row_collapse opspace_wrist_escape
                 opspace_head_escape opspace_elbow_escape)
if(TARGET hosttest_good_test_nan)
  add_dependencies(test_closed_loop hosttest_good_test_nan hosttest_good_test_throw)
  target_compile_definitions(test_closed_loop PRIVATE
                             OPSPACE_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/test_plugins/good")
endif()
opspace_add_test(test_metrics SOURCES test_metrics.cpp LIBS opspace_runner opspace_alloc_counter)
opspace_add_test(test_run_status SOURCES test_run_status.cpp test_window_cache.cpp
                 LIBS opspace_runner)
add_dependencies(test_run_status opspace_osc_plain opspace_row_collapse)
opspace_add_test(test_trace SOURCES test_trace.cpp test_format_g7.cpp LIBS opspace_runner)
opspace_add_test(test_actuator SOURCES test_actuator.cpp LIBS opspace_runner)
target_include_directories(test_actuator PRIVATE ${PROJECT_SOURCE_DIR}/apps/runner/src)
opspace_add_test(test_generic_arm SOURCES test_generic_arm.cpp LIBS opspace_runner)
add_dependencies(test_generic_arm opspace_osc_plain opspace_dls opspace_svd_collapse
                 opspace_joint_fallback)
