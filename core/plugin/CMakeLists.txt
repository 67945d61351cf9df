# opspace_plugin: strategy and potential interfaces, parameter schemas, the host that loads
# plugins (Boost.DLL), registration; what strategies share (strategy_util, potential_util).
opspace_add_layer(plugin PUBLIC_LIBS opspace_puma opspace_math Boost::filesystem ${CMAKE_DL_LIBS})
# The host finds the build's plugin folder beside this library in the build tree.
target_compile_definitions(opspace_plugin PRIVATE
  OPSPACE_BUILD_PLUGIN_DIR="${OPSPACE_PLUGIN_DIR}"
  OPSPACE_BUILD_CORE_DIR="$<TARGET_FILE_DIR:opspace_plugin>")
