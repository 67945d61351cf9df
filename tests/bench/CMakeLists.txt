# End-to-end tests of `opspace bench` (the child-process pool and its tables), driven by
# test_bench.py: determinism across --jobs, a crashing plugin, and a bad bench file.
include(${PROJECT_SOURCE_DIR}/cmake/OpspacePlugin.cmake)

set(BENCHTEST_CRASH_DIR ${CMAKE_BINARY_DIR}/test_plugins/crash)
opspace_add_plugin(test_crash SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/crash_strategy.cpp
                   OUTPUT_DIR ${BENCHTEST_CRASH_DIR} TARGET benchtest_crash)
opspace_test_plugin_use_pch(benchtest_crash)

set(BENCHTEST_SOURCE_DIR ${PROJECT_SOURCE_DIR})
set(BENCHTEST_CRASH_PLUGIN ${BENCHTEST_CRASH_DIR}/opspace_test_crash.so)
set(BENCHTEST_CRASH_BENCH ${CMAKE_CURRENT_BINARY_DIR}/crash.yaml)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/crash.yaml.in ${BENCHTEST_CRASH_BENCH} @ONLY)

find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND)
  set(BENCHTEST_PYTHON ${Python3_EXECUTABLE})
else()
  set(BENCHTEST_PYTHON /usr/bin/python3)
endif()

# The sanitizer build's opspace does not count heap allocations (core/CMakeLists.txt).
if(OPSPACE_SANITIZE)
  set(BENCHTEST_COUNTS_ALLOCS 0)
else()
  set(BENCHTEST_COUNTS_ALLOCS 1)
endif()

# Each test is one unittest class of test_bench.py, run through the opspace program.
foreach(pair IN ITEMS jobs_determinism:JobsDeterminism crash:CrashingPlugin bad_entry:BadEntry
                     logging:Logging)
  string(REPLACE ":" ";" pair ${pair})
  list(GET pair 0 name)
  list(GET pair 1 class)
  add_test(NAME bench_${name}
           COMMAND ${BENCHTEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_bench.py -v ${class})
  set_tests_properties(bench_${name} PROPERTIES
    TIMEOUT 120
    ENVIRONMENT "OPSPACE_EXE=$<TARGET_FILE:opspace>;BENCHTEST_DIR=${CMAKE_CURRENT_SOURCE_DIR};BENCHTEST_CRASH_BENCH=${BENCHTEST_CRASH_BENCH};BENCHTEST_CRASH_PLUGIN=${BENCHTEST_CRASH_PLUGIN};BENCHTEST_COUNTS_ALLOCS=${BENCHTEST_COUNTS_ALLOCS}")
endforeach()

# Output safety (test_output_safety.py): the bench's marker and swap, --out paths, safe names,
# UTF-8 in JSON, signals and stale staging folders.
foreach(class IN ITEMS Marker OutPaths Names Utf8 Signals)
  string(TOLOWER ${class} name)
  add_test(NAME bench_out_${name}
           COMMAND ${BENCHTEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_output_safety.py -v ${class})
  set_tests_properties(bench_out_${name} PROPERTIES
    TIMEOUT 240
    ENVIRONMENT "OPSPACE_EXE=$<TARGET_FILE:opspace>;BENCHTEST_DIR=${CMAKE_CURRENT_SOURCE_DIR}")
endforeach()
