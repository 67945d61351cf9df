# OPSPACE_PCH: one precompiled header for every test program (tests/ and the plugins' own tests):
# GoogleTest, Eigen and the standard headers most tests include (tests/pch/test_pch.hpp), parsed
# once instead of in each of about 100 test sources of each build. opspace_test_pch (a program
# never run, with the compile flags of every test program) builds it; each test program reuses it
# (REUSE_FROM). GCC refuses a header precompiled with other flags, or with a macro the user does
# not define the same (so the hosts define none of their own: no OPSPACE_SOURCE_DIR, no
# <target>_EXPORTS), with -Winvalid-pch, which -Werror makes an error: a mismatch fails the build
# instead of slowing it. The libraries, the opspace program and the plugins are compiled as
# without it.
# Off by default when the compiler launcher is ccache: ccache does not cache a compile that uses
# a precompiled header unless its sloppiness has pch_defines,time_macros, and a warm ccache is
# quicker anyway. CI builds from a clean clone without ccache, with it.
if(CMAKE_CXX_COMPILER_LAUNCHER MATCHES "ccache")
  set(_opspace_pch_default OFF)
else()
  set(_opspace_pch_default ON)
endif()
option(OPSPACE_PCH "Precompile the test programs' common headers (default: ON unless ccache)"
       ${_opspace_pch_default})
# opspace_test_use_pch(<target>): <target>, a test program, reuses the precompiled header.
function(opspace_test_use_pch target)
  if(TARGET opspace_test_pch)
    target_precompile_headers(${target} REUSE_FROM opspace_test_pch)
  endif()
endfunction()

# opspace_test_plugin_use_pch(<target>): <target>, a test plugin, reuses the second one (below).
function(opspace_test_plugin_use_pch target)
  if(TARGET opspace_test_plugin_pch)
    target_precompile_headers(${target} REUSE_FROM opspace_test_plugin_pch)
  endif()
endfunction()

if(NOT OPSPACE_PCH)
  return()
endif()
find_package(GTest REQUIRED)
add_executable(opspace_test_pch ${PROJECT_SOURCE_DIR}/tests/pch/test_pch_main.cpp)
target_link_libraries(opspace_test_pch PRIVATE GTest::gtest Eigen3::Eigen opspace_warnings)
target_precompile_headers(opspace_test_pch PRIVATE ${PROJECT_SOURCE_DIR}/tests/pch/test_pch.hpp)

# The test plugins (tests/host, tests/validation, tests/bench: small libraries built under many
# names and flags) share a second one, with the flags of opspace_add_plugin: Boost.DLL's alias
# header and Eigen, nothing of opspace (the test plugins redefine its version and ABI macros).
add_library(opspace_test_plugin_pch MODULE ${PROJECT_SOURCE_DIR}/tests/pch/test_pch_main.cpp)
set_target_properties(opspace_test_plugin_pch PROPERTIES CXX_VISIBILITY_PRESET hidden
                      VISIBILITY_INLINES_HIDDEN ON DEFINE_SYMBOL "")
target_compile_options(opspace_test_plugin_pch PRIVATE $<$<CXX_COMPILER_ID:GNU>:-fno-gnu-unique>)
target_link_libraries(opspace_test_plugin_pch PRIVATE Boost::filesystem Eigen3::Eigen
                                                      opspace_warnings)
target_precompile_headers(opspace_test_plugin_pch PRIVATE
                          ${PROJECT_SOURCE_DIR}/tests/pch/test_plugin_pch.hpp)
