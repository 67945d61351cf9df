# Install rules and the CMake package, so that `cmake --install build --prefix P` gives
#   P/bin/opspace                         the command (RUNPATH $ORIGIN/../lib)
#   P/lib/libopspace_{math,puma,plugin}.so  the plugin SDK (exported as opspace::plugin, which
#                                         brings opspace::puma and opspace::math)
#   P/lib/libopspace_config.so            the YAML layer of the program (not exported)
#   P/lib/opspace/plugins/opspace_*.so    the bundled plugins (install rule in opspace_add_plugin)
#   P/lib/opspace/modules/opspace_*.so    the program's modules, loaded on demand: the engines, the
#                                         viewer, the sweep merge (rule in opspace_add_module)
#   P/include/opspace/...                 the public headers
#   P/share/opspace/{robots,configs,scripts/report.py}, python/opspace_report (the report)
#   P/share/doc/opspace/                  writing-plugins.md, notation.md, scenario-config.md,
#                                         robot-description.md
#   P/lib/cmake/opspace/                  opspaceConfig.cmake, version, targets, OpspacePlugin.cmake,
#                                         opspaceBuildInfo.cmake (compiler, Eigen, flags) and
#                                         opspaceAbi.cmake (interface version, ABI tag)
# An external project: find_package(opspace REQUIRED), opspace_add_plugin(x SOURCES x.cpp).
# Included at the end of the top-level CMakeLists.txt (every target exists by then).
include(CMakePackageConfigHelpers)

set(OPSPACE_CMAKE_INSTALL_DIR lib/cmake/opspace)
set(OPSPACE_SDK_DIR ${CMAKE_BINARY_DIR}/sdk)

# --- programs, library, headers, data -------------------------------------------------------
# The SDK: math, puma and plugin; nothing of config or the runner.
foreach(_opspace_layer IN ITEMS math puma plugin)
  # $ORIGIN: each layer finds the ones below it beside itself (a plugin's test links only
  # opspace::plugin; the executable's RUNPATH does not apply to its libraries' own dependencies).
  set_target_properties(opspace_${_opspace_layer} PROPERTIES EXPORT_NAME ${_opspace_layer}
                                                            INSTALL_RPATH "$ORIGIN")
  install(TARGETS opspace_${_opspace_layer} EXPORT opspaceTargets
          LIBRARY DESTINATION lib
          INCLUDES DESTINATION include)
endforeach()
# The program's own library (not part of the SDK: no headers, no export).
set_target_properties(opspace_config PROPERTIES INSTALL_RPATH "$ORIGIN")
install(TARGETS opspace_config LIBRARY DESTINATION lib)
# The SDK headers: exactly those hashed into the fingerprint (OPSPACE_SDK_INCLUDE_DIRS, set in
# plugins/CMakeLists.txt), each root's opspace/ folder into include/.
foreach(_opspace_sdk_root IN LISTS OPSPACE_SDK_INCLUDE_DIRS)
  install(DIRECTORY ${_opspace_sdk_root}/opspace DESTINATION include)
endforeach()

set_target_properties(opspace PROPERTIES INSTALL_RPATH "$ORIGIN/../lib")
install(TARGETS opspace EXPORT opspaceTargets RUNTIME DESTINATION bin)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/robots ${PROJECT_SOURCE_DIR}/configs
        DESTINATION share/opspace)
install(PROGRAMS ${PROJECT_SOURCE_DIR}/scripts/report.py ${PROJECT_SOURCE_DIR}/scripts/sweep_report.py
        DESTINATION share/opspace/scripts)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/python/opspace_report DESTINATION share/opspace/python
        PATTERN __pycache__ EXCLUDE)
install(FILES ${PROJECT_SOURCE_DIR}/docs/writing-plugins.md ${PROJECT_SOURCE_DIR}/docs/notation.md
              ${PROJECT_SOURCE_DIR}/docs/scenario-config.md ${PROJECT_SOURCE_DIR}/docs/robot-description.md
        DESTINATION share/doc/opspace)

# --- what plugins must match: recorded at configure time --------------------------------------
string(TOUPPER "${CMAKE_BUILD_TYPE}" _opspace_bt)
set(_opspace_flags "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_opspace_bt}}")
string(STRIP "${_opspace_flags}" _opspace_flags)
separate_arguments(_opspace_flag_list UNIX_COMMAND "${_opspace_flags}")
set(_opspace_arch_flags "")
set(_opspace_ndebug OFF)
foreach(_f IN LISTS _opspace_flag_list)
  if(_f MATCHES "^-m")  # -march=, -mtune=, -mavx2, -mfma, ...: SIMD and alignment of Eigen types
    list(APPEND _opspace_arch_flags "${_f}")
  elseif(_f STREQUAL "-DNDEBUG")
    set(_opspace_ndebug ON)
  elseif(_f STREQUAL "-UNDEBUG")
    set(_opspace_ndebug OFF)
  endif()
endforeach()
file(WRITE ${OPSPACE_SDK_DIR}/opspaceBuildInfo.cmake
"# Recorded when opspace was configured (cmake/OpspacePackage.cmake): what opspace_add_plugin
# matches and what opspaceConfig.cmake checks in a project that builds plugins.
set(OPSPACE_HOST_CXX_COMPILER_ID \"${CMAKE_CXX_COMPILER_ID}\")
set(OPSPACE_HOST_CXX_COMPILER_VERSION \"${CMAKE_CXX_COMPILER_VERSION}\")
set(OPSPACE_HOST_CXX_COMPILER \"${CMAKE_CXX_COMPILER}\")
set(OPSPACE_HOST_EIGEN_VERSION \"${Eigen3_VERSION}\")
set(OPSPACE_HOST_BOOST_VERSION \"${Boost_VERSION_STRING}\")
set(OPSPACE_HOST_BUILD_TYPE \"${CMAKE_BUILD_TYPE}\")
set(OPSPACE_HOST_CXX_FLAGS \"${_opspace_flags}\")
set(OPSPACE_HOST_ARCH_FLAGS \"${_opspace_arch_flags}\")
set(OPSPACE_HOST_NDEBUG ${_opspace_ndebug})
set(OPSPACE_HOST_SANITIZE ${OPSPACE_SANITIZE})
")

# --- the host's interface version and ABI tag: from the built library ------------------------
add_executable(opspace_abi_info ${PROJECT_SOURCE_DIR}/cmake/opspace_abi_info.cpp)
target_link_libraries(opspace_abi_info PRIVATE opspace_plugin opspace_warnings)
set_target_properties(opspace_abi_info PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${OPSPACE_SDK_DIR})
add_custom_command(OUTPUT ${OPSPACE_SDK_DIR}/opspaceAbi.cmake
                   COMMAND opspace_abi_info ${OPSPACE_SDK_DIR}/opspaceAbi.cmake
                   DEPENDS opspace_abi_info
                   COMMENT "Recording the opspace host's interface version and ABI tag")
add_custom_target(opspace_abi_record ALL DEPENDS ${OPSPACE_SDK_DIR}/opspaceAbi.cmake)

# --- the package ----------------------------------------------------------------------------
install(EXPORT opspaceTargets NAMESPACE opspace:: DESTINATION ${OPSPACE_CMAKE_INSTALL_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/opspaceConfig.cmake.in
                              ${OPSPACE_SDK_DIR}/opspaceConfig.cmake
                              INSTALL_DESTINATION ${OPSPACE_CMAKE_INSTALL_DIR})
write_basic_package_version_file(${OPSPACE_SDK_DIR}/opspaceConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${OPSPACE_SDK_DIR}/opspaceConfig.cmake
              ${OPSPACE_SDK_DIR}/opspaceConfigVersion.cmake
              ${OPSPACE_SDK_DIR}/opspaceBuildInfo.cmake
              ${OPSPACE_SDK_DIR}/opspaceAbi.cmake
              ${PROJECT_SOURCE_DIR}/cmake/OpspacePlugin.cmake
        DESTINATION ${OPSPACE_CMAKE_INSTALL_DIR})
