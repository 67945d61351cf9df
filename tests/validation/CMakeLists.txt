# Validation of user input and plugins that misbehave: malformed configs through the real
# `opspace` program (run, bench and validate), every shipped config validated, and the host's
# checks of slow and NaN-returning plugins (test plugins in test_plugins/validation/).
include(${PROJECT_SOURCE_DIR}/cmake/OpspacePlugin.cmake)

set(VALIDATION_PLUGIN_DIR ${CMAKE_BINARY_DIR}/test_plugins/validation)
set(VALIDATION_PLUGINS "")
foreach(pair IN ITEMS test_slow:slow_strategy test_slow_potential:slow_potential
                      test_nan_potential:nan_potential)
  string(REPLACE ":" ";" pair ${pair})
  list(GET pair 0 name)
  list(GET pair 1 source)
  opspace_add_plugin(${name} SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/plugins/${source}.cpp
                     OUTPUT_DIR ${VALIDATION_PLUGIN_DIR} TARGET validationtest_${name})
  opspace_test_plugin_use_pch(validationtest_${name})
  list(APPEND VALIDATION_PLUGINS validationtest_${name})
endforeach()

# The shipped configs name every plugin of plugins/.
set(SHIPPED_PLUGINS "")
file(GLOB plugin_dirs LIST_DIRECTORIES true ${PROJECT_SOURCE_DIR}/plugins/*)
foreach(dir IN LISTS plugin_dirs)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
    list(APPEND SHIPPED_PLUGINS ${targets})
  endif()
endforeach()

opspace_add_test(test_validation SOURCES test_malformed.cpp test_shipped_configs.cpp
                 test_command_line.cpp test_yaml_tree.cpp
                 LIBS opspace_process opspace_config)
target_compile_definitions(test_validation PRIVATE OPSPACE_EXE="$<TARGET_FILE:opspace>"
                           OPSPACE_VALIDATION_PLUGIN_DIR="${VALIDATION_PLUGIN_DIR}")
add_dependencies(test_validation opspace ${SHIPPED_PLUGINS} ${VALIDATION_PLUGINS})

opspace_add_test(test_misbehaving_plugins SOURCES test_misbehaving_plugins.cpp
                 LIBS opspace_runner opspace_alloc_counter)
target_compile_definitions(test_misbehaving_plugins PRIVATE
                           OPSPACE_VALIDATION_PLUGIN_DIR="${VALIDATION_PLUGIN_DIR}")
add_dependencies(test_misbehaving_plugins ${SHIPPED_PLUGINS} ${VALIDATION_PLUGINS})

# Each run's config.yaml, written whole (writeScenarioYaml), reads back as the run's scenario.
opspace_add_test(test_run_config SOURCES test_run_config.cpp LIBS opspace_runner)
add_dependencies(test_run_config ${SHIPPED_PLUGINS})
