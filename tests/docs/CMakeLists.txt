# Every repository path named in README.md and docs/*.md exists.
add_test(NAME doc_paths COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_doc_paths.py
                                ${CMAKE_SOURCE_DIR})
# Runs no program of this build: the same under ASan, so left out of it.
opspace_asan_skip("runs no program of this build" TESTS doc_paths)
