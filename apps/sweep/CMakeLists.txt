# opspace_sweep: `opspace sweep` (sweep files, manifest, shards, merge into SQLite, Slurm scripts).
find_package(SQLite3 REQUIRED)
file(GLOB OPSPACE_SWEEP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(opspace_sweep STATIC ${OPSPACE_SWEEP_SOURCES})
target_include_directories(opspace_sweep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(opspace_sweep PUBLIC opspace_runner PRIVATE SQLite::SQLite3 opspace_warnings)
