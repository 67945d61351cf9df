find_package(CLI11 REQUIRED)
add_executable(opspace
  main.cpp
  option_checks.cpp
  cmd_model.cpp
  cmd_plugins.cpp
  cmd_run.cpp
  cmd_run_batch.cpp
  error_exit.cpp
  cmd_bench.cpp
  report_process.cpp
  cmd_validate.cpp
  cmd_new_plugin.cpp
  new_plugin_sources.cpp
  data_dir.cpp
  cmd_snapshot.cpp
  cmd_sweep.cpp
  snapshot_frames.cpp
  log_options.cpp
)
target_link_libraries(opspace PRIVATE opspace_config opspace_runner_core opspace_plant_modules opspace_viewer opspace_sweep opspace_alloc_counter CLI11::CLI11
                                      spdlog::spdlog
                                      opspace_warnings)
target_compile_definitions(opspace PRIVATE OPSPACE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_compile_definitions(opspace PRIVATE OPSPACE_INSTALL_DATA_DIR="${CMAKE_INSTALL_PREFIX}/share/opspace")
set_target_properties(opspace PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
# The modules the program loads on demand (sim/modules): built with it.
add_dependencies(opspace opspace_simbody_engine opspace_mujoco_engine opspace_simbody_viewer
                 opspace_sweep_merge)
