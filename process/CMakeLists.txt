# opspace_process: starting and reaping child processes (arguments as a vector, never a shell
# string), with signal forwarding. Used by the runner (bench runs, snapshots, the report), the
# sweep and the viewer's Xvfb; it depends on nothing of opspace.
add_library(opspace_process STATIC src/children.cpp src/find_program.cpp)
target_include_directories(opspace_process PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(opspace_process PRIVATE opspace_warnings)
