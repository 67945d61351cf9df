# opspace_sweep: `opspace sweep` (sweep files, manifest, shards, Slurm scripts). The merge into
# SQLite (merge/) is the module opspace_sweep_merge.so, which the program loads for a merge only.
find_package(SQLite3 REQUIRED)
file(GLOB OPSPACE_SWEEP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(opspace_sweep STATIC ${OPSPACE_SWEEP_SOURCES})
target_include_directories(opspace_sweep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(opspace_sweep PUBLIC opspace_runner_core
                      PRIVATE opspace_modules opspace_warnings)
opspace_add_module(sweep_merge SOURCES merge/merge.cpp LIBS opspace_sweep SQLite::SQLite3)
