# Every repository path named in README.md and docs/*.md exists.
add_test(NAME doc_paths COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_doc_paths.py
                                ${CMAKE_SOURCE_DIR})
