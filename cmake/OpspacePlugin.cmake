# opspace_add_plugin(<name> SOURCES a.cpp ... [OUTPUT_DIR dir] [TARGET target])
# Builds the plugin library opspace_<name>.so (a MODULE: loaded, never linked) into OUTPUT_DIR
# (default: ${OPSPACE_PLUGIN_DIR}, where the host looks). TARGET names the CMake target
# (default opspace_<name>), for building one plugin name twice, as the host tests do.
# Hidden visibility: only the Boost.DLL entry points of register.hpp (and the few Boost types
# marked visible) are exported.
function(opspace_add_plugin name)
  cmake_parse_arguments(P "" "OUTPUT_DIR;TARGET" "SOURCES" ${ARGN})
  if(NOT P_SOURCES)
    message(FATAL_ERROR "opspace_add_plugin(${name}): no SOURCES")
  endif()
  if(NOT P_OUTPUT_DIR)
    set(P_OUTPUT_DIR "${OPSPACE_PLUGIN_DIR}")
  endif()
  if(NOT P_TARGET)
    set(P_TARGET "opspace_${name}")
  endif()
  add_library(${P_TARGET} MODULE ${P_SOURCES})
  set_target_properties(${P_TARGET} PROPERTIES
    PREFIX ""
    OUTPUT_NAME "opspace_${name}"
    LIBRARY_OUTPUT_DIRECTORY "${P_OUTPUT_DIR}"
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  # Boost.System's header-only categories are static locals of default visibility; GCC makes
  # them STB_GNU_UNIQUE, which makes glibc never unload the library. Without: dlclose unloads,
  # and a plugin object outliving its handle fails loudly in tests instead of by luck.
  target_compile_options(${P_TARGET} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-fno-gnu-unique>)
  target_link_libraries(${P_TARGET} PRIVATE opspace_core opspace_warnings)
endfunction()
