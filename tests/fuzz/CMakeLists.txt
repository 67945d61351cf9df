# fuzz_loaders: the libFuzzer targets of this folder (robot description and scenario loaders),
# built with Clang in a build tree of their own (OPSPACE_FUZZ, in fuzz/ of this build) and run for
# a bounded time each on a copy of corpus/. Exits 77 (CTest: skipped, with the reason) without
# clang-14 and libFuzzer (scripts/deps --fuzz). The first run builds core with Clang (minutes).
add_test(NAME fuzz_loaders
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh --build-dir ${CMAKE_BINARY_DIR}/fuzz)
set_tests_properties(fuzz_loaders PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 1200 LABELS fuzz)
