cmake_minimum_required(VERSION 3.22)
project(opspace VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(OPSPACE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(OPSPACE_WERROR "Treat warnings as errors on opspace targets" ON)
option(OPSPACE_BUILD_TESTS "Build the test suite" ON)
option(OPSPACE_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

# Release without NDEBUG: Debian's Simbody 3.7 was built without it and its headers change class
# layout under NDEBUG (docs/toolchain.md). Eigen's own asserts are turned off instead.
string(REPLACE "-DNDEBUG" "" CMAKE_CXX_FLAGS_RELEASE "${CMAKE_CXX_FLAGS_RELEASE}")
string(REPLACE "-DNDEBUG" "" CMAKE_CXX_FLAGS_RELWITHDEBINFO "${CMAKE_CXX_FLAGS_RELWITHDEBINFO}")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# OPSPACE_FUZZ: a Clang build of the core layers and the libFuzzer targets of tests/fuzz only (no
# Simbody, apps or plugins), configured by tests/fuzz/run_fuzz.sh for the fuzz_loaders test.
option(OPSPACE_FUZZ "Build only the core layers (opspace_math ... opspace_config) and the libFuzzer targets (Clang)" OFF)
if(OPSPACE_FUZZ)
  include(tests/fuzz/FuzzBuild.cmake)
  return()
endif()

find_package(Simbody REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS filesystem)
find_package(spdlog REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(urdfdom REQUIRED)  # URDF robot descriptions (core/config)
find_package(CLI11 QUIET)

# Flags for every target that is ours (never for third-party code).
add_library(opspace_warnings INTERFACE)
target_compile_options(opspace_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                                                  -Wnon-virtual-dtor -Wno-deprecated-copy)
if(OPSPACE_WERROR)
  target_compile_options(opspace_warnings INTERFACE -Werror)
endif()
target_compile_definitions(opspace_warnings INTERFACE $<$<CONFIG:Release>:EIGEN_NO_DEBUG>)
if(OPSPACE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # GCC's manual warns that sanitizers raise false-positive warnings; seen here: -Warray-bounds in
  # Simbody's inlined Rotation, -Wmaybe-uninitialized in std::regex. The release build checks both.
  target_compile_options(opspace_warnings INTERFACE -Wno-array-bounds -Wno-maybe-uninitialized)
endif()

set(OPSPACE_PLUGIN_DIR "${CMAKE_BINARY_DIR}/plugins" CACHE INTERNAL "")
set(OPSPACE_SOURCE_DIR "${CMAKE_SOURCE_DIR}")

if(OPSPACE_BUILD_TESTS)
  enable_testing()  # before plugins/: opspace_add_plugin(... TESTS ...) registers their tests
  include(cmake/TestPch.cmake)  # the test programs' precompiled header (OPSPACE_PCH)
endif()
add_subdirectory(process)  # child processes: no opspace dependency, used by sim and apps
add_subdirectory(core)
add_subdirectory(plugins)
add_subdirectory(sim)
add_subdirectory(apps)
include(cmake/OpspacePackage.cmake)  # install rules and the CMake package (find_package(opspace))

if(OPSPACE_BUILD_TESTS)
  add_subdirectory(tests)
endif()

if(OPSPACE_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
