# opspace_modules: loads the program's modules (opspace_<name>.so in <program>/../lib/opspace/
# modules) on demand: the engines (sim/plant) and the viewer (sim/viewer).
set(OPSPACE_MODULE_DIR "${CMAKE_BINARY_DIR}/lib/opspace/modules" CACHE INTERNAL "")
add_library(opspace_modules STATIC src/module.cpp)
target_include_directories(opspace_modules PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(opspace_modules PRIVATE ${CMAKE_DL_LIBS} opspace_warnings)

# opspace_add_module(<name> SOURCES ... LIBS ...): opspace_<name>.so, a MODULE in
# OPSPACE_MODULE_DIR and installed to lib/opspace/modules (RUNPATH: lib/, for opspace's own
# libraries). Only its entry points are exported.
function(opspace_add_module name)
  cmake_parse_arguments(M "" "" "SOURCES;LIBS" ${ARGN})
  add_library(opspace_${name} MODULE ${M_SOURCES})
  target_link_libraries(opspace_${name} PRIVATE ${M_LIBS} opspace_warnings)
  set_target_properties(opspace_${name} PROPERTIES PREFIX "" OUTPUT_NAME opspace_${name}
                        LIBRARY_OUTPUT_DIRECTORY ${OPSPACE_MODULE_DIR}
                        CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
                        INSTALL_RPATH "$ORIGIN/../..")
  # The static libraries inside keep their symbols to themselves (bound within the module).
  target_link_options(opspace_${name} PRIVATE -Wl,--no-undefined -Wl,--exclude-libs,ALL)
  install(TARGETS opspace_${name} LIBRARY DESTINATION lib/opspace/modules)
endfunction()
