# The controller's side in four layers, each a shared library over the ones before it (README
# "Layout"); never SimTK. Sources: every src/*.cpp of the layer.
#   math    opspace_math    robot model (Model, Data), OSC maths, collapse, SO(3): Eigen only
#   puma    opspace_puma    the PUMA's eq. 6 measures, degenerate directions, closed-form IK,
#                           the singularity detector
#   plugin  opspace_plugin  plugin interfaces, parameter schema, host, registration (no YAML)
#   config  opspace_config  YAML: robot description files, scenarios, plugin params blocks
# The installed SDK (cmake/OpspacePackage.cmake) is math, puma and plugin.
function(opspace_add_layer name)
  cmake_parse_arguments(L "" "" "PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
  add_library(opspace_${name} SHARED ${sources})
  add_library(opspace::${name} ALIAS opspace_${name})
  target_include_directories(opspace_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:include>)
  target_link_libraries(opspace_${name} PUBLIC ${L_PUBLIC_LIBS}
                                        PRIVATE ${L_PRIVATE_LIBS} opspace_warnings)
endfunction()

add_subdirectory(math)
add_subdirectory(puma)
add_subdirectory(plugin)
add_subdirectory(config)
