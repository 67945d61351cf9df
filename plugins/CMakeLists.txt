# Every subfolder with a CMakeLists.txt is a plugin: <name>/{<name>.hpp, <name>.cpp, register.cpp,
# test_<name>.cpp}, built by opspace_add_plugin(<name> SOURCES ... TESTS ...).
include(${PROJECT_SOURCE_DIR}/cmake/OpspacePlugin.cmake)

# The headers' hash of the fingerprint (plugin_info.hpp) over the SDK headers: the include roots
# whose opspace/ folders the package installs (cmake/OpspacePackage.cmake installs exactly these).
# Compiled into the host and into every plugin of this tree (opspace_add_plugin reads the cache
# variable).
set(OPSPACE_SDK_INCLUDE_DIRS ${PROJECT_SOURCE_DIR}/core/math/include ${PROJECT_SOURCE_DIR}/core/puma/include
    ${PROJECT_SOURCE_DIR}/core/plugin/include CACHE INTERNAL "")
opspace_sdk_headers_hash(_opspace_sdk_hash ${OPSPACE_SDK_INCLUDE_DIRS})
set(OPSPACE_SDK_HEADERS_HASH "${_opspace_sdk_hash}" CACHE INTERNAL "")
target_compile_definitions(opspace_plugin PRIVATE
                           OPSPACE_SDK_HEADERS_HASH="${OPSPACE_SDK_HEADERS_HASH}")

# The plugins' tests share the fixtures of tests/ (the PUMA model, the allocation check, the
# strategy and potential scenes) and count allocations (opspace_alloc_counter).
set(OPSPACE_PLUGIN_TEST_LIBS opspace_config opspace_alloc_counter)
set(OPSPACE_PLUGIN_TEST_INCLUDES
    ${PROJECT_SOURCE_DIR}/tests/support ${PROJECT_SOURCE_DIR}/tests/potentials
    ${PROJECT_SOURCE_DIR}/tests/baselines ${PROJECT_SOURCE_DIR}/tests/strategies
    ${PROJECT_SOURCE_DIR}/plugins/row_collapse ${PROJECT_SOURCE_DIR}/plugins/svd_collapse
    ${PROJECT_SOURCE_DIR}/plugins/osc_plain)

file(GLOB OPSPACE_PLUGIN_SUBDIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT OPSPACE_PLUGIN_SUBDIRS)
foreach(dir IN LISTS OPSPACE_PLUGIN_SUBDIRS)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
