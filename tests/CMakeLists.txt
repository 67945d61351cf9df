find_package(GTest REQUIRED)
include(GoogleTest)

# opspace_add_test(NAME SOURCES a.cpp ... LIBS lib ...): one GoogleTest executable, registered
# with CTest per test case. Tests find data through OPSPACE_SOURCE_DIR.
function(opspace_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main opspace_warnings)
  target_compile_definitions(${name} PRIVATE OPSPACE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                             OPSPACE_BINARY_DIR="${CMAKE_BINARY_DIR}")
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/support)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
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
