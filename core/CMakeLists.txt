# opspace_core: the controller's side (model, OSC maths, plugin interfaces and host, scenarios).
# Eigen, yaml-cpp, Boost.DLL; never SimTK. Sources: every src/*.cpp.
file(GLOB OPSPACE_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(opspace_core SHARED ${OPSPACE_CORE_SOURCES})
add_library(opspace::core ALIAS opspace_core)
target_include_directories(opspace_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(opspace_core PUBLIC Eigen3::Eigen yaml-cpp Boost::filesystem ${CMAKE_DL_LIBS}
                                   PRIVATE opspace_warnings)
target_compile_definitions(opspace_core PRIVATE
  OPSPACE_BUILD_PLUGIN_DIR="${OPSPACE_PLUGIN_DIR}"
  OPSPACE_BUILD_CORE_DIR="$<TARGET_FILE_DIR:opspace_core>")

# Counting operator new for programs that report heap allocations per cycle (not under ASan,
# which must keep its own allocator). PUBLIC: the tests' allocation checks know it is off.
add_library(opspace_alloc_counter OBJECT alloc/replace_new.cpp)
target_link_libraries(opspace_alloc_counter PUBLIC opspace_core PRIVATE opspace_warnings)
if(OPSPACE_SANITIZE)
  target_compile_definitions(opspace_alloc_counter PUBLIC OPSPACE_NO_REPLACE_NEW)
endif()
