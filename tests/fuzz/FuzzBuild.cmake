# Included by the top-level CMakeLists.txt when OPSPACE_FUZZ is on: the core layers and the fuzz
# targets only, instrumented for libFuzzer with ASan and UBSan. Needs Clang (clang-14 and
# libclang-rt-14-dev on Debian 12); tests/fuzz/run_fuzz.sh configures it.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "OPSPACE_FUZZ needs Clang (libFuzzer), got ${CMAKE_CXX_COMPILER_ID}: "
                      "configure with -DCMAKE_CXX_COMPILER=clang++-14")
endif()

find_package(Boost 1.74 REQUIRED COMPONENTS filesystem)
find_package(yaml-cpp REQUIRED)
find_package(urdfdom REQUIRED)  # URDF robot descriptions (core/config)

# The main (gcc) build gates the warnings; here they are shown but never fatal.
add_library(opspace_warnings INTERFACE)
target_compile_options(opspace_warnings INTERFACE -Wall -Wextra -Wno-deprecated-copy)
set(OPSPACE_PLUGIN_DIR "${CMAKE_BINARY_DIR}/plugins" CACHE INTERNAL "")
set(OPSPACE_SOURCE_DIR "${CMAKE_SOURCE_DIR}")

# Coverage for libFuzzer in core too; a sanitizer report aborts (a crash the fuzzer keeps).
add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                    -fno-omit-frame-pointer)
add_link_options(-fsanitize=address,undefined)

add_subdirectory(core)

foreach(target IN ITEMS robot_description scenario urdf)
  add_executable(fuzz_${target} ${CMAKE_CURRENT_SOURCE_DIR}/tests/fuzz/fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE opspace_config opspace_warnings)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${target} PRIVATE OPSPACE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endforeach()
