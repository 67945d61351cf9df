# opspace_viewer: the Simbody visualizer of a run (`opspace run --visualize`, `opspace snapshot`),
# its pictures and the X server it may need. The program's side (Viewer, which loads the module
# opspace_simbody_viewer.so at its first use, and the X tools) is Simbody-free; the module draws
# the plant's own Simbody system (puma_system).
add_library(opspace_viewer STATIC src/viewer_proxy.cpp src/x11_tools.cpp)
add_library(opspace::viewer ALIAS opspace_viewer)
target_include_directories(opspace_viewer PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(opspace_viewer PUBLIC opspace_plant_api opspace_puma
                      PRIVATE opspace_modules opspace_process opspace_warnings)
# The viewer's pictures: read from the X server (libX11, which libsimbody-dev brings) and written
# with libpng (scripts/deps).
find_package(X11 REQUIRED)
find_package(PNG REQUIRED)
opspace_add_module(simbody_viewer
  SOURCES src/viewer.cpp src/window_capture.cpp src/png_file.cpp src/x11_tools.cpp
  LIBS opspace_plant_simbody opspace_puma ${Simbody_LIBRARIES} X11::X11 PNG::PNG opspace_process
       spdlog::spdlog)
target_include_directories(opspace_simbody_viewer PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include
                                                          ${CMAKE_CURRENT_SOURCE_DIR}/../plant/src)
target_include_directories(opspace_simbody_viewer SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
target_compile_options(opspace_simbody_viewer PRIVATE -UNDEBUG)

# The viewer's program, simbody-visualizer (Debian: libsimbody3.7, in Simbody_VIZ_DIR). Debian's
# SimTKsimbody was built without NDEBUG, so its Visualizer looks for "simbody-visualizer_d",
# first in the folder of the running program: bin/simbody-visualizer_d (next to `opspace`, built
# and installed) is src/visualizer_launcher.cpp, which gives the real program a parent-death
# signal (Simbody's fork sets none) and becomes it. The viewer also falls back to naming the real
# program itself (SIMBODY_VISUALIZER_NAME) when the launcher is missing.
find_program(OPSPACE_SIMBODY_VISUALIZER simbody-visualizer HINTS ${Simbody_VIZ_DIR}
             /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/simbody/libexec)
if(OPSPACE_SIMBODY_VISUALIZER)
  get_filename_component(OPSPACE_SIMBODY_VISUALIZER_REAL "${OPSPACE_SIMBODY_VISUALIZER}" REALPATH)
  foreach(_t IN ITEMS opspace_viewer opspace_simbody_viewer)
    target_compile_definitions(${_t} PRIVATE
      OPSPACE_SIMBODY_VISUALIZER="${OPSPACE_SIMBODY_VISUALIZER_REAL}")
  endforeach()
  add_executable(opspace_visualizer_launcher src/visualizer_launcher.cpp)
  set_target_properties(opspace_visualizer_launcher PROPERTIES OUTPUT_NAME simbody-visualizer_d
                        RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  target_compile_definitions(opspace_visualizer_launcher PRIVATE
    OPSPACE_SIMBODY_VISUALIZER="${OPSPACE_SIMBODY_VISUALIZER_REAL}")
  target_link_libraries(opspace_visualizer_launcher PRIVATE opspace_warnings)
  # Earlier builds made bin/simbody-visualizer_d a symbolic link to the real program: remove it
  # first, so that the linker never writes through it.
  add_custom_command(TARGET opspace_visualizer_launcher PRE_LINK
    COMMAND ${CMAKE_COMMAND} -E rm -f ${CMAKE_BINARY_DIR}/bin/simbody-visualizer_d)
  add_dependencies(opspace_viewer opspace_visualizer_launcher)
  install(CODE "file(REMOVE \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/bin/simbody-visualizer_d\")")
  install(TARGETS opspace_visualizer_launcher RUNTIME DESTINATION bin)
else()
  message(STATUS "simbody-visualizer not found: `opspace run --visualize` and `opspace snapshot` "
                 "will say so (it ships in Debian's libsimbody3.7)")
endif()
