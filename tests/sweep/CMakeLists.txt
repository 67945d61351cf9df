# End-to-end tests of `opspace sweep`, driven by test_sweep.py (plan, bad files, run, resume,
# crashes, merge) and test_slurm.py (a one-node Slurm started by the test; skipped without it).
# One ctest per test method, read from test_sweep.py, so that each has its own time limit (the
# ASan suite runs every sweep several times slower) and ctest -j spreads them.
set(SWEEPTEST_PYTHON /usr/bin/python3)
# A limit that catches a hang, not a slow machine: the longest method takes about 20 s in Release on a loaded machine;
# the sanitizer build runs the same sweeps about 15 times slower.
if(OPSPACE_SANITIZE)
  set(SWEEPTEST_TIMEOUT 900)
else()
  set(SWEEPTEST_TIMEOUT 300)
endif()
math(EXPR SWEEPTEST_CALL_TIMEOUT "${SWEEPTEST_TIMEOUT} * 4 / 5")  # one `opspace sweep` call
set(SWEEPTEST_ENV "OPSPACE_EXE=$<TARGET_FILE:opspace>;SWEEPTEST_DIR=${CMAKE_CURRENT_SOURCE_DIR};SWEEPTEST_CRASH_PLUGIN=${CMAKE_BINARY_DIR}/test_plugins/crash/opspace_test_crash.so;SWEEPTEST_CALL_TIMEOUT=${SWEEPTEST_CALL_TIMEOUT}")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS test_sweep.py)
file(STRINGS test_sweep.py _lines REGEX "^class [A-Za-z]+\\(SweepTest\\)|^    def test_")
foreach(_line IN LISTS _lines)
  if(_line MATCHES "^class ([A-Za-z]+)")
    set(_class ${CMAKE_MATCH_1})
    continue()
  endif()
  string(REGEX REPLACE "^    def (test_[a-z0-9_]+).*" "\\1" _method "${_line}")
  string(TOLOWER ${_class} _name)
  string(REGEX REPLACE "^test_" "" _short ${_method})
  add_test(NAME sweep_${_name}_${_short}
           COMMAND ${SWEEPTEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep.py -v ${_class}.${_method})
  set_tests_properties(sweep_${_name}_${_short} PROPERTIES TIMEOUT ${SWEEPTEST_TIMEOUT}
                        ENVIRONMENT "${SWEEPTEST_ENV}")
endforeach()
add_test(NAME sweep_slurm COMMAND ${SWEEPTEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_slurm.py -v)
set_tests_properties(sweep_slurm PROPERTIES TIMEOUT ${SWEEPTEST_TIMEOUT} ENVIRONMENT "${SWEEPTEST_ENV}"
                     SKIP_REGULAR_EXPRESSION "SKIPPED: slurm")
