# opspace_add_plugin(<name> SOURCES a.cpp ... [TESTS test_a.cpp ...] [TEST_LIBS lib ...]
#                    [OUTPUT_DIR dir] [TARGET target] [NO_INSTALL])
#
# Builds the plugin library opspace_<name>.so (a MODULE: loaded, never linked). One definition for
# the opspace build tree (plugins/, tests/) and for projects that do find_package(opspace): the
# package installs this file and its opspaceConfig.cmake includes it. Every plugin has the same
# layout: <name>/{<name>.hpp, <name>.cpp, register.cpp (the registration line), test_<name>.cpp}.
#
#   TESTS       GoogleTest sources of the plugin's own test: one program test_<name> (GTest::gtest
#               and gtest_main) built from them and the plugin's SOURCES but register.cpp (so a test
#               may use the class directly), linked to opspace::plugin and TEST_LIBS, registered
#               with CTest per test case (gtest_discover_tests; call enable_testing() first). It
#               depends on the plugin library, which a test can also load through the host from
#               OPSPACE_TEST_PLUGIN_FILE (the library's path). Not built when OPSPACE_BUILD_TESTS
#               is defined and OFF. In the opspace tree the variables OPSPACE_PLUGIN_TEST_LIBS and
#               OPSPACE_PLUGIN_TEST_INCLUDES (plugins/CMakeLists.txt) add the shared fixtures.
#   OUTPUT_DIR  where the library goes. Default: ${OPSPACE_PLUGIN_DIR} (in the opspace build tree,
#               the folder the host searches; another project may set the variable too), else
#               ${CMAKE_BINARY_DIR}/plugins.
#   TARGET      the CMake target (default opspace_<name>), for building one plugin name twice,
#               as the host tests do.
#   NO_INSTALL  no install rule. Without it, a plugin built into the default folder is installed
#               to <prefix>/lib/opspace/plugins (where an opspace installed in <prefix> looks);
#               one given an OUTPUT_DIR is not installed (test fixtures).
#
# Every plugin: C++17, hidden visibility (only the Boost.DLL entry points of register.hpp, and
# the few Boost types marked visible, are exported), -fno-gnu-unique (below), linked to
# opspace::plugin (an ALIAS of opspace_plugin in the build tree, the imported target of the package).
#
# Built against the installed package, a plugin also gets what the host was built with, as
# recorded in the package (opspaceBuildInfo.cmake): the same NDEBUG state (the host's Release
# keeps asserts: Debian's Simbody changes class layout under NDEBUG, and NDEBUG is part of the
# ABI tag), the host's architecture flags (-m...: SIMD width and Eigen's alignment are part of the
# tag), EIGEN_NO_DEBUG in Release, the sanitizers if the host has them, and the warning flags of
# the opspace tree (-Werror when OPSPACE_PLUGIN_WERROR is ON). At configure time the first call
# compiles a probe with this project's flags and compares the interface version and ABI tag it
# gets with the host's (opspaceAbi.cmake, written by the built libopspace_plugin); a difference
# stops with both values named, instead of a plugin the host refuses at load.

# opspace_sdk_headers_hash(<out> <root>...): the first 16 hex digits of the SHA-256 of every
# <root>/opspace/**/*.hpp, by path relative to its root and content (sorted by path): the headers
# part of the fingerprint (plugin_info.hpp). The same text in the opspace tree
# (core/{math,puma,plugin}/include) and in an installed prefix (include/) gives the same hash.
# Editing one of them re-runs CMake.
function(opspace_sdk_headers_hash out)
  set(entries "")
  foreach(root IN LISTS ARGN)
    file(GLOB_RECURSE headers RELATIVE "${root}" CONFIGURE_DEPENDS "${root}/opspace/*.hpp")
    foreach(h IN LISTS headers)
      file(SHA256 "${root}/${h}" sum)
      list(APPEND entries "${h} ${sum}")
      set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${root}/${h}")
    endforeach()
  endforeach()
  if(NOT entries)
    _opspace_plugin_fail("no SDK headers under '${ARGN}' (opspace/*.hpp)")
  endif()
  list(SORT entries)
  string(JOIN "\n" text ${entries})
  string(SHA256 hash "${text}")
  string(SUBSTRING "${hash}" 0 16 hash)
  set(${out} "${hash}" PARENT_SCOPE)
endfunction()

function(_opspace_plugin_fail)
  string(JOIN "" msg ${ARGV})
  message(FATAL_ERROR "opspace: ${msg}")
endfunction()

# Flags a package-built plugin gets to match the host (see above). Sets ${out_options},
# ${out_definitions} and ${out_link_options} in the caller.
function(_opspace_host_match_flags out_options out_definitions out_link_options)
  set(options ${OPSPACE_HOST_ARCH_FLAGS})
  set(definitions "")
  set(link_options "")
  if(OPSPACE_HOST_NDEBUG)
    list(APPEND definitions NDEBUG)
  else()
    list(APPEND options -UNDEBUG)
  endif()
  if(OPSPACE_HOST_SANITIZE)
    list(APPEND options -fsanitize=address,undefined -fno-omit-frame-pointer)
    list(APPEND link_options -fsanitize=address,undefined)
  endif()
  set(${out_options} "${options}" PARENT_SCOPE)
  set(${out_definitions} "${definitions}" PARENT_SCOPE)
  set(${out_link_options} "${link_options}" PARENT_SCOPE)
endfunction()

# Compiles a probe with this project's compiler and flags plus the host-matching ones and checks
# its interface version and ABI tag against the host's. Once per configure and flag set.
function(_opspace_check_plugin_abi)
  if(OPSPACE_SKIP_ABI_PROBE)
    return()
  endif()
  get_property(done GLOBAL PROPERTY _OPSPACE_ABI_PROBE_DONE)
  if(done)
    return()
  endif()
  set_property(GLOBAL PROPERTY _OPSPACE_ABI_PROBE_DONE TRUE)

  if(CMAKE_BUILD_TYPE)
    set(config "${CMAKE_BUILD_TYPE}")
  else()
    set(config "NoConfig")
  endif()
  string(TOUPPER "${config}" config_uc)
  _opspace_host_match_flags(options definitions link_options)
  set(defs ${options})
  foreach(d IN LISTS definitions)
    list(APPEND defs "-D${d}")
  endforeach()
  if(config STREQUAL "Release")
    list(APPEND defs -DEIGEN_NO_DEBUG)
  endif()
  set(flags "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION} ${CMAKE_CXX_FLAGS} "
            "${CMAKE_CXX_FLAGS_${config_uc}} ${defs} ${OPSPACE_HOST_ABI_TAG} ${opspace_DIR}")
  string(MD5 key "${flags}")
  set(cache_var "_OPSPACE_ABI_PROBE_${key}")
  if(NOT DEFINED ${cache_var})
    set(dir "${CMAKE_BINARY_DIR}/CMakeFiles/opspace_abi_probe")
    file(WRITE "${dir}/probe.cpp" [=[
// Written by opspace_add_plugin: the interface version and ABI tag a plugin of this project gets.
#include "opspace/plugin/plugin_info.hpp"
extern const char opspace_probe_abi[];
extern const char opspace_probe_iface[];
const char opspace_probe_abi[] = "OPSPACE_PROBE_ABI[" OPSPACE_ABI_TAG "]";
const char opspace_probe_iface[] = "OPSPACE_PROBE_IFACE[" OPSPACE_STR(OPSPACE_INTERFACE_VERSION) "]";
]=])
    set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
    set(CMAKE_TRY_COMPILE_CONFIGURATION "${config}")
    try_compile(ok "${dir}/build" SOURCES "${dir}/probe.cpp"
                COMPILE_DEFINITIONS ${defs}
                LINK_LIBRARIES opspace::plugin
                CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF
                OUTPUT_VARIABLE log
                COPY_FILE "${dir}/probe.a")
    if(NOT ok)
      _opspace_plugin_fail("could not compile the ABI probe with this project's flags "
                           "(${dir}/probe.cpp):\n${log}")
    endif()
    file(STRINGS "${dir}/probe.a" abi REGEX "OPSPACE_PROBE_ABI\\[")
    file(STRINGS "${dir}/probe.a" iface REGEX "OPSPACE_PROBE_IFACE\\[")
    string(REGEX REPLACE ".*OPSPACE_PROBE_ABI\\[([^]]*)\\].*" "\\1" abi "${abi}")
    string(REGEX REPLACE ".*OPSPACE_PROBE_IFACE\\[([^]]*)\\].*" "\\1" iface "${iface}")
    set(${cache_var} "${iface};${abi}" CACHE INTERNAL "opspace plugin ABI probe")
  endif()
  list(GET ${cache_var} 0 iface)
  list(GET ${cache_var} 1 abi)
  if(NOT iface STREQUAL "${OPSPACE_HOST_INTERFACE_VERSION}")
    _opspace_plugin_fail("plugins of this project would have interface version ${iface}, the "
                         "installed opspace host expects ${OPSPACE_HOST_INTERFACE_VERSION} "
                         "(headers and library of ${opspace_DIR} disagree: reinstall opspace)")
  endif()
  if(NOT abi STREQUAL "${OPSPACE_HOST_ABI_TAG}")
    _opspace_plugin_fail(
      "plugins of this project would have ABI tag '${abi}', the installed opspace host has "
      "'${OPSPACE_HOST_ABI_TAG}' (the host refuses such plugins). The tag is compiler/Eigen/"
      "NDEBUG/arch-SIMD/alignment. opspace was built with ${OPSPACE_HOST_CXX_COMPILER_ID} "
      "${OPSPACE_HOST_CXX_COMPILER_VERSION}, Eigen ${OPSPACE_HOST_EIGEN_VERSION}, "
      "flags '${OPSPACE_HOST_CXX_FLAGS}'. This project uses ${CMAKE_CXX_COMPILER_ID} "
      "${CMAKE_CXX_COMPILER_VERSION}, flags '${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${config_uc}}' "
      "(build type '${CMAKE_BUILD_TYPE}'). Remove the differing flags (e.g. -march/-m...).")
  endif()
endfunction()

# The test program of opspace_add_plugin's TESTS (see above).
function(_opspace_add_plugin_test name plugin_target)
  if(DEFINED OPSPACE_BUILD_TESTS AND NOT OPSPACE_BUILD_TESTS)
    return()
  endif()
  if(NOT TARGET GTest::gtest_main)
    find_package(GTest REQUIRED)
  endif()
  include(GoogleTest)
  set(sources ${ARGN})
  list(FILTER sources EXCLUDE REGEX "(^|/)register\\.cpp$")
  set(test test_${name})
  add_executable(${test} ${sources})
  set_target_properties(${test} PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON
                                           CXX_EXTENSIONS OFF)
  target_link_libraries(${test} PRIVATE opspace::plugin ${OPSPACE_PLUGIN_TEST_LIBS} ${P_TEST_LIBS}
                                        GTest::gtest GTest::gtest_main)
  target_include_directories(${test} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                             ${OPSPACE_PLUGIN_TEST_INCLUDES})
  target_compile_definitions(${test} PRIVATE
    OPSPACE_TEST_PLUGIN_FILE="$<TARGET_FILE:${plugin_target}>")
  if(TARGET opspace_warnings)
    target_link_libraries(${test} PRIVATE opspace_warnings)
    target_compile_definitions(${test} PRIVATE OPSPACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               OPSPACE_BINARY_DIR="${PROJECT_BINARY_DIR}")
  else()
    _opspace_host_match_flags(options definitions link_options)
    target_compile_options(${test} PRIVATE ${options})
    target_compile_definitions(${test} PRIVATE ${definitions} $<$<CONFIG:Release>:EIGEN_NO_DEBUG>)
    if(link_options)
      target_link_options(${test} PRIVATE ${link_options})
    endif()
  endif()
  add_dependencies(${test} ${plugin_target})
  if(TARGET opspace_test_pch)  # the opspace tree's tests' precompiled header (TestPch.cmake)
    target_precompile_headers(${test} REUSE_FROM opspace_test_pch)
  endif()
  gtest_discover_tests(${test} DISCOVERY_TIMEOUT 60)
endfunction()

function(opspace_add_plugin name)
  cmake_parse_arguments(P "NO_INSTALL" "OUTPUT_DIR;TARGET" "SOURCES;TESTS;TEST_LIBS" ${ARGN})
  if(P_UNPARSED_ARGUMENTS)
    _opspace_plugin_fail("opspace_add_plugin(${name}): unknown arguments '${P_UNPARSED_ARGUMENTS}'")
  endif()
  if(NOT P_SOURCES)
    _opspace_plugin_fail("opspace_add_plugin(${name}): no SOURCES")
  endif()
  if(NOT name MATCHES "^[A-Za-z0-9_]+$")
    _opspace_plugin_fail("opspace_add_plugin(${name}): a plugin name is letters, digits and '_' "
                         "(the host finds it as opspace_<name>.so)")
  endif()
  set(install_it TRUE)
  if(P_NO_INSTALL OR P_OUTPUT_DIR)
    set(install_it FALSE)
  endif()
  if(NOT P_OUTPUT_DIR)
    if(OPSPACE_PLUGIN_DIR)
      set(P_OUTPUT_DIR "${OPSPACE_PLUGIN_DIR}")
    else()
      set(P_OUTPUT_DIR "${CMAKE_BINARY_DIR}/plugins")
    endif()
  endif()
  if(NOT P_TARGET)
    set(P_TARGET "opspace_${name}")
  endif()
  if(NOT TARGET opspace::plugin)
    _opspace_plugin_fail("opspace_add_plugin(${name}): no target opspace::plugin "
                         "(call find_package(opspace REQUIRED) first)")
  endif()

  add_library(${P_TARGET} MODULE ${P_SOURCES})
  set_target_properties(${P_TARGET} PROPERTIES
    PREFIX ""
    OUTPUT_NAME "opspace_${name}"
    SUFFIX ".so"
    LIBRARY_OUTPUT_DIRECTORY "${P_OUTPUT_DIR}"
    CXX_STANDARD 17
    CXX_STANDARD_REQUIRED ON
    CXX_EXTENSIONS OFF
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  # Boost.System's header-only categories are static locals of default visibility; GCC makes
  # them STB_GNU_UNIQUE, which makes glibc never unload the library. Without: dlclose unloads,
  # and a plugin object outliving its handle fails loudly in tests instead of by luck.
  target_compile_options(${P_TARGET} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-fno-gnu-unique>)
  target_link_libraries(${P_TARGET} PRIVATE opspace::plugin)
  # The headers' hash of the fingerprint: the opspace tree's (plugins/CMakeLists.txt), else that
  # of the installed headers this plugin compiles against (opspaceConfig.cmake).
  if(NOT OPSPACE_SDK_HEADERS_HASH)
    opspace_sdk_headers_hash(OPSPACE_SDK_HEADERS_HASH ${OPSPACE_SDK_INCLUDE_DIRS})
    set(OPSPACE_SDK_HEADERS_HASH "${OPSPACE_SDK_HEADERS_HASH}" PARENT_SCOPE)
  endif()
  target_compile_definitions(${P_TARGET} PRIVATE
                             OPSPACE_SDK_HEADERS_HASH="${OPSPACE_SDK_HEADERS_HASH}")

  if(TARGET opspace_warnings)
    # The opspace build tree: its own flags and warnings (-Werror unless OPSPACE_WERROR is OFF).
    target_link_libraries(${P_TARGET} PRIVATE opspace_warnings)
  else()
    # Against the installed package: match the host, then check the result once.
    _opspace_host_match_flags(options definitions link_options)
    target_compile_options(${P_TARGET} PRIVATE ${options})
    target_compile_definitions(${P_TARGET} PRIVATE ${definitions}
                                                   $<$<CONFIG:Release>:EIGEN_NO_DEBUG>)
    if(link_options)
      target_link_options(${P_TARGET} PRIVATE ${link_options})
    endif()
    set(warnings -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wno-deprecated-copy)
    if(OPSPACE_PLUGIN_WERROR)
      list(APPEND warnings -Werror)
    endif()
    target_compile_options(${P_TARGET} PRIVATE
      "$<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:${warnings}>")
    _opspace_check_plugin_abi()
  endif()

  if(install_it)
    install(TARGETS ${P_TARGET} LIBRARY DESTINATION lib/opspace/plugins)
  endif()
  if(P_TESTS)
    _opspace_add_plugin_test(${name} ${P_TARGET} ${P_TESTS} ${P_SOURCES})
  endif()
endfunction()
