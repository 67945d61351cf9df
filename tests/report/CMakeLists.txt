# scripts/report.py on a small synthetic bench folder (Debian's python3 + python3-matplotlib).
add_test(NAME report_script COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_report.py)
set_tests_properties(report_script PROPERTIES TIMEOUT 900)
add_test(NAME report_engines COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_report_engines.py)
# Python only (no program of this build runs): the same under ASan, so left out of it.
opspace_asan_skip("runs no program of this build" TESTS report_script report_engines)
