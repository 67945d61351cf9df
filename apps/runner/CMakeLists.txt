# opspace_runner: the closed loop (plant <-> controller), metrics, trace and run files.
file(GLOB OPSPACE_RUNNER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(opspace_runner STATIC ${OPSPACE_RUNNER_SOURCES})
target_include_directories(opspace_runner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(opspace_runner PUBLIC opspace_core opspace_sim opspace_process
                      spdlog::spdlog PRIVATE opspace_warnings)
execute_process(COMMAND git describe --always --dirty --abbrev=12
                WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_VARIABLE OPSPACE_GIT_REVISION
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT OPSPACE_GIT_REVISION)
  set(OPSPACE_GIT_REVISION unknown)
endif()
set_source_files_properties(src/run_files.cpp PROPERTIES
  COMPILE_DEFINITIONS OPSPACE_GIT_REVISION="${OPSPACE_GIT_REVISION}")
