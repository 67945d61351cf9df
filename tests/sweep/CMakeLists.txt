# End-to-end tests of `opspace sweep`, driven by test_sweep.py (plan, bad files, run, resume,
# crashes, merge) and test_slurm.py (a one-node Slurm started by the test; skipped without it).
set(SWEEPTEST_PYTHON /usr/bin/python3)
set(SWEEPTEST_ENV "OPSPACE_EXE=$<TARGET_FILE:opspace>;SWEEPTEST_DIR=${CMAKE_CURRENT_SOURCE_DIR};SWEEPTEST_CRASH_PLUGIN=${CMAKE_BINARY_DIR}/test_plugins/crash/opspace_test_crash.so")
foreach(class IN ITEMS Plan BadFiles RunAndMerge)
  string(TOLOWER ${class} name)
  add_test(NAME sweep_${name}
           COMMAND ${SWEEPTEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep.py -v ${class})
  set_tests_properties(sweep_${name} PROPERTIES TIMEOUT 300 ENVIRONMENT "${SWEEPTEST_ENV}")
endforeach()
add_test(NAME sweep_slurm COMMAND ${SWEEPTEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_slurm.py -v)
set_tests_properties(sweep_slurm PROPERTIES TIMEOUT 300 ENVIRONMENT "${SWEEPTEST_ENV}"
                     SKIP_REGULAR_EXPRESSION "SKIPPED: slurm")
