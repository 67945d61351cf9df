# Example out-of-tree plugins: built only through the installed opspace package.
#   cmake -S examples/plugins -B /tmp/ex -DCMAKE_PREFIX_PATH=<opspace prefix>
#   cmake --build /tmp/ex          -> /tmp/ex/plugins/opspace_task_priority.so, opspace_manipulability.so
#   OPSPACE_PLUGIN_PATH=/tmp/ex/plugins <prefix>/bin/opspace bench /tmp/ex/bench.yaml --out /tmp/ex/bench
cmake_minimum_required(VERSION 3.22)
project(opspace_example_plugins LANGUAGES CXX)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)  # as the opspace host
endif()

find_package(opspace 0.1 REQUIRED)

opspace_add_plugin(task_priority SOURCES task_priority.cpp)
opspace_add_plugin(manipulability SOURCES manipulability.cpp)

# A bench file comparing the example strategy with the bundled ones on the installed scenarios.
configure_file(bench.yaml.in ${CMAKE_BINARY_DIR}/bench.yaml @ONLY)
