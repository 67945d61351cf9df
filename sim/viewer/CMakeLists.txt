# opspace_viewer: the Simbody visualizer of a run (`opspace run --visualize`, `opspace snapshot`),
# its pictures and the X server it may need. Draws the plant's own Simbody system (puma_system).
add_library(opspace_viewer STATIC
  src/viewer.cpp
  src/window_capture.cpp
  src/png_file.cpp
  src/x11_tools.cpp
)
add_library(opspace::viewer ALIAS opspace_viewer)
target_include_directories(opspace_viewer PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_include_directories(opspace_viewer PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../plant/src)
target_include_directories(opspace_viewer SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
# The viewer's pictures: read from the X server (libX11, which libsimbody-dev brings) and written
# with libpng (scripts/deps).
find_package(X11 REQUIRED)
find_package(PNG REQUIRED)
target_link_libraries(opspace_viewer PUBLIC opspace_plant opspace_puma
                      PRIVATE ${Simbody_LIBRARIES} X11::X11 PNG::PNG opspace_process spdlog::spdlog
                              opspace_warnings)
target_compile_options(opspace_viewer PRIVATE -UNDEBUG)

# The viewer's program, simbody-visualizer (Debian: libsimbody3.7, in Simbody_VIZ_DIR). Debian's
# SimTKsimbody was built without NDEBUG, so its Visualizer looks for "simbody-visualizer_d",
# first in the folder of the running program: the build links that name to the real program in
# bin/ (next to `opspace`), and so does the install. The viewer also falls back to naming the real
# program itself (SIMBODY_VISUALIZER_NAME) when the link is missing. Nobody makes links by hand.
find_program(OPSPACE_SIMBODY_VISUALIZER simbody-visualizer HINTS ${Simbody_VIZ_DIR}
             /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/simbody/libexec)
if(OPSPACE_SIMBODY_VISUALIZER)
  get_filename_component(OPSPACE_SIMBODY_VISUALIZER_REAL "${OPSPACE_SIMBODY_VISUALIZER}" REALPATH)
  target_compile_definitions(opspace_viewer PRIVATE
    OPSPACE_SIMBODY_VISUALIZER="${OPSPACE_SIMBODY_VISUALIZER_REAL}")
  set(OPSPACE_VISUALIZER_LINK ${CMAKE_BINARY_DIR}/bin/simbody-visualizer_d)
  add_custom_command(OUTPUT ${OPSPACE_VISUALIZER_LINK}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/bin
    COMMAND ${CMAKE_COMMAND} -E create_symlink ${OPSPACE_SIMBODY_VISUALIZER_REAL}
            ${OPSPACE_VISUALIZER_LINK}
    COMMENT "Linking bin/simbody-visualizer_d -> ${OPSPACE_SIMBODY_VISUALIZER_REAL}")
  add_custom_target(opspace_visualizer_link ALL DEPENDS ${OPSPACE_VISUALIZER_LINK})
  add_dependencies(opspace_viewer opspace_visualizer_link)
  install(CODE "file(MAKE_DIRECTORY \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/bin\")
    file(CREATE_LINK \"${OPSPACE_SIMBODY_VISUALIZER_REAL}\"
         \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/bin/simbody-visualizer_d\" SYMBOLIC)")
else()
  message(STATUS "simbody-visualizer not found: `opspace run --visualize` and `opspace snapshot` "
                 "will say so (it ships in Debian's libsimbody3.7)")
endif()
