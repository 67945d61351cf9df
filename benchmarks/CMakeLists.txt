# opspace_perf: Google Benchmark timings of the model update and of each strategy's compute,
# at a regular and a singular (wrist lock) state, with heap allocations per iteration; the plant
# (one 1 ms period against the bare Simbody chain) and whole runs (plant_perf.cpp); the plant
# engines' control period and an ideal 4 s run in each (perf_engines.cpp); the in-process parts of
# a run's start-up: YAML, robot and scenario loading, plant construction (perf_startup.cpp).
find_package(benchmark REQUIRED)

add_executable(opspace_perf perf_main.cpp plant_perf.cpp perf_engines.cpp perf_startup.cpp)
target_link_libraries(opspace_perf PRIVATE opspace_config opspace_runner opspace_plant
                      opspace_alloc_counter opspace_warnings ${Simbody_LIBRARIES})
# plant_perf.cpp builds the bare chain from the plant's own system builder (sim/plant/src) and includes
# Simbody: never with NDEBUG (docs/toolchain.md).
target_include_directories(opspace_perf PRIVATE ${CMAKE_SOURCE_DIR}/sim/plant/src)
target_include_directories(opspace_perf SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
set_source_files_properties(plant_perf.cpp PROPERTIES COMPILE_OPTIONS -UNDEBUG)
if(TARGET benchmark::benchmark_main)
  target_link_libraries(opspace_perf PRIVATE benchmark::benchmark benchmark::benchmark_main)
else()
  target_link_libraries(opspace_perf PRIVATE benchmark::benchmark)
  target_compile_definitions(opspace_perf PRIVATE OPSPACE_PERF_OWN_MAIN)
endif()
# Imported targets' include folders are SYSTEM already; make it explicit for the benchmark headers.
get_target_property(_opspace_bm_inc benchmark::benchmark INTERFACE_INCLUDE_DIRECTORIES)
if(_opspace_bm_inc)
  target_include_directories(opspace_perf SYSTEM PRIVATE ${_opspace_bm_inc})
endif()
target_compile_definitions(opspace_perf PRIVATE OPSPACE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
set_target_properties(opspace_perf PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")

# The plugins are loaded at run time from the build's plugin folder: build them with the program.
foreach(_p osc_plain row_collapse svd_collapse dls joint_fallback wrist_escape head_escape elbow_escape)
  if(TARGET opspace_${_p})
    add_dependencies(opspace_perf opspace_${_p})
  endif()
endforeach()
