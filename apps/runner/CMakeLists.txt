# opspace_runner_core: the closed loop (plant <-> controller), metrics, trace and run files, on
# the plant's interface only. opspace_runner: with both engines linked in (tests, benchmarks);
# the program links the core and loads the engine a run names (sim/plant, opspace_plant_modules).
file(GLOB OPSPACE_RUNNER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(opspace_runner_core STATIC ${OPSPACE_RUNNER_SOURCES})
target_include_directories(opspace_runner_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(Threads REQUIRED)  # the run's log thread (src/run_log_thread.hpp)
target_link_libraries(opspace_runner_core PUBLIC opspace_config opspace_plant_api opspace_process
                      spdlog::spdlog Threads::Threads PRIVATE opspace_warnings)
add_library(opspace_runner INTERFACE)
target_link_libraries(opspace_runner INTERFACE opspace_runner_core opspace_plant)
# The source revision in provenance (opspaceRevision()), read at every build, not at configure
# time: the target rewrites revision.cpp only when `git describe` changed, so then only that file
# recompiles and the programs relink.
set(OPSPACE_REVISION_CPP ${CMAKE_CURRENT_BINARY_DIR}/generated/revision.cpp)
add_custom_target(opspace_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUTPUT=${OPSPACE_REVISION_CPP}
          -P ${CMAKE_SOURCE_DIR}/cmake/Revision.cmake
  BYPRODUCTS ${OPSPACE_REVISION_CPP}
  COMMENT "Source revision for provenance" VERBATIM)
target_sources(opspace_runner_core PRIVATE ${OPSPACE_REVISION_CPP})
add_dependencies(opspace_runner_core opspace_revision)
