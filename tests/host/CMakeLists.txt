# Plugin host and parameter tests. The test plugins go to test_plugins/<case>/, away from the
# real plugin folder, one folder per situation the host must handle:
#   good/    valid: test_good, test_potential, test_nan, test_throw, test_puma_only (requires
#            puma_geometry)
#   shadow/  a second opspace_test_good.so (version 2.0.0): first in the search path wins
#   bad/     refused: other interface version, other ABI tag, other fingerprint (as built against
#            other SDK headers), a requirement the host does not know, no info record, a text
#            file, a
#            directory named like a plugin, a name that does not match the file name
#   dup/     opspace_dup.so and a misnamed copy, opspace_dup_copy.so, declaring 'dup' too
include(${PROJECT_SOURCE_DIR}/cmake/OpspacePlugin.cmake)
set(TEST_PLUGIN_DIR ${CMAKE_BINARY_DIR}/test_plugins)
set(TEST_PLUGIN_SRC ${CMAKE_CURRENT_SOURCE_DIR}/plugins)
set(TEST_PLUGIN_TARGETS "")

# host_test_plugin(<case> <name> <source> [definitions...])
function(host_test_plugin case name source)
  set(target hosttest_${case}_${name})
  opspace_add_plugin(${name} SOURCES ${TEST_PLUGIN_SRC}/${source}
                     OUTPUT_DIR ${TEST_PLUGIN_DIR}/${case} TARGET ${target})
  opspace_test_plugin_use_pch(${target})
  if(ARGN)
    target_compile_definitions(${target} PRIVATE ${ARGN})
  endif()
  set(TEST_PLUGIN_TARGETS ${TEST_PLUGIN_TARGETS} ${target} PARENT_SCOPE)
endfunction()

host_test_plugin(good test_good test_good.cpp)
host_test_plugin(good test_potential test_potential.cpp)
host_test_plugin(good test_nan test_nan.cpp)
host_test_plugin(good test_throw test_throw.cpp)
host_test_plugin(good test_puma_only test_good.cpp TEST_PLUGIN_NAME="test_puma_only"
                 TEST_PLUGIN_REQUIRES="puma_geometry")
host_test_plugin(shadow test_good test_good.cpp TEST_PLUGIN_VERSION="2.0.0")
host_test_plugin(bad test_iface test_good.cpp TEST_PLUGIN_NAME="test_iface"
                 OPSPACE_INTERFACE_VERSION=999)
host_test_plugin(bad test_abi test_good.cpp TEST_PLUGIN_NAME="test_abi"
                 OPSPACE_ABI_TAG="other-abi")
host_test_plugin(bad test_fingerprint test_good.cpp TEST_PLUGIN_NAME="test_fingerprint"
                 OPSPACE_FINGERPRINT="sdk-0123456789abcdef/other")
host_test_plugin(bad test_unknown_req test_good.cpp TEST_PLUGIN_NAME="test_unknown_req"
                 TEST_PLUGIN_REQUIRES="puma_geometry,warp_drive")
host_test_plugin(bad test_misnamed test_good.cpp TEST_PLUGIN_NAME="test_other_name")
host_test_plugin(dup dup test_good.cpp TEST_PLUGIN_NAME="dup")
host_test_plugin(dup dup_copy test_good.cpp TEST_PLUGIN_NAME="dup")

# A real shared library without the info record (not a MODULE of opspace: no opspace_plugin).
add_library(hosttest_bad_noinfo MODULE ${TEST_PLUGIN_SRC}/no_info.cpp)
set_target_properties(hosttest_bad_noinfo PROPERTIES PREFIX "" OUTPUT_NAME opspace_test_noinfo
                      LIBRARY_OUTPUT_DIRECTORY ${TEST_PLUGIN_DIR}/bad)
list(APPEND TEST_PLUGIN_TARGETS hosttest_bad_noinfo)
file(WRITE ${TEST_PLUGIN_DIR}/bad/opspace_garbage.so "not a shared library\n")
file(MAKE_DIRECTORY ${TEST_PLUGIN_DIR}/bad/opspace_test_dir.so)

# A real shared library without the plugin entry points: the compiler's libasan (the issue's case;
# the test skips it when the compiler has none) besides libopspace_plugin.
execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                OUTPUT_VARIABLE HOSTTEST_LIBASAN OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
opspace_add_test(test_host SOURCES test_parameters.cpp test_plugin_host.cpp test_plugin_files.cpp
                 LIBS opspace_config)
target_compile_definitions(test_host PRIVATE OPSPACE_TEST_PLUGIN_DIR="${TEST_PLUGIN_DIR}"
                           OPSPACE_PLUGIN_LIBRARY="$<TARGET_FILE:opspace_plugin>"
                           OPSPACE_LIBASAN="${HOSTTEST_LIBASAN}")
add_dependencies(test_host ${TEST_PLUGIN_TARGETS})

# The same through the real program (run, bench, validate, plugins, new-plugin, model).
opspace_add_test(test_host_cli SOURCES test_host_cli.cpp LIBS opspace_config opspace_process)
target_compile_definitions(test_host_cli PRIVATE OPSPACE_EXE="$<TARGET_FILE:opspace>"
                           OPSPACE_TEST_PLUGIN_DIR="${TEST_PLUGIN_DIR}"
                           OPSPACE_LIBASAN="${HOSTTEST_LIBASAN}")
add_dependencies(test_host_cli opspace hosttest_good_test_good opspace_osc_plain
                 opspace_row_collapse)
