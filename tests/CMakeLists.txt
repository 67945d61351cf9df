find_package(GTest REQUIRED)
include(GoogleTest)

# opspace_add_test(NAME SOURCES a.cpp ... LIBS lib ...): one GoogleTest executable, registered
# with CTest per test case, with the shared precompiled header (cmake/TestPch.cmake). Tests find
# data through OPSPACE_SOURCE_DIR.
function(opspace_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main opspace_warnings)
  target_compile_definitions(${name} PRIVATE OPSPACE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                             OPSPACE_BINARY_DIR="${CMAKE_BINARY_DIR}")
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/support)
  opspace_test_use_pch(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

# opspace_asan_skip(<reason> TESTS name ...): labels these tests asan_skip, which scripts/test-asan
# leaves out of the sanitizer suite (they run in the Release suite). Only for tests whose code
# paths other tests run under ASan; the reason (a few words) is required, the comment beside the
# call gives it in full. An add_test of the calling folder is labelled at once; a GoogleTest case
# (Suite.Case, registered only when ctest reads the tree) by a file ctest includes after the
# cases, so call this after opspace_add_test. A name that matches no test labels nothing: after
# a rename the test runs under ASan again (never fewer checks unnoticed).
function(opspace_asan_skip reason)
  cmake_parse_arguments(S "" "" "TESTS" ${ARGN})
  if(NOT reason OR NOT S_TESTS)
    message(FATAL_ERROR "opspace_asan_skip: a reason and TESTS are required")
  endif()
  set(file ${CMAKE_CURRENT_BINARY_DIR}/asan_skip.cmake)
  get_property(started DIRECTORY PROPERTY OPSPACE_ASAN_SKIP_FILE SET)
  if(NOT started)
    file(WRITE ${file} "# opspace_asan_skip (tests/CMakeLists.txt)\n")
    set_property(DIRECTORY PROPERTY OPSPACE_ASAN_SKIP_FILE ${file})
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${file})
  endif()
  file(APPEND ${file} "# ${reason}\n")
  foreach(t IN LISTS S_TESTS)
    if(TEST ${t})  # an add_test of this folder
      set_property(TEST ${t} APPEND PROPERTY LABELS asan_skip)
    else()
      file(APPEND ${file} "set_tests_properties([=[${t}]=] PROPERTIES LABELS asan_skip)\n")
    endif()
  endforeach()
endfunction()

# Every subfolder with a CMakeLists.txt is a test suite.
file(GLOB OPSPACE_TEST_SUBDIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT OPSPACE_TEST_SUBDIRS)
# host/ first: other suites use its test plugins.
list(REMOVE_ITEM OPSPACE_TEST_SUBDIRS ${CMAKE_CURRENT_SOURCE_DIR}/host)
list(PREPEND OPSPACE_TEST_SUBDIRS ${CMAKE_CURRENT_SOURCE_DIR}/host)
foreach(dir IN LISTS OPSPACE_TEST_SUBDIRS)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
