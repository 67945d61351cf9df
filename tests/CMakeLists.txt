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

add_subdirectory(core)
add_subdirectory(sim)
