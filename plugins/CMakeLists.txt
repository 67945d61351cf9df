# Every subfolder with a CMakeLists.txt is a plugin (or a few): each calls opspace_add_plugin.
include(${PROJECT_SOURCE_DIR}/cmake/OpspacePlugin.cmake)

file(GLOB OPSPACE_PLUGIN_SUBDIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT OPSPACE_PLUGIN_SUBDIRS)
foreach(dir IN LISTS OPSPACE_PLUGIN_SUBDIRS)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
