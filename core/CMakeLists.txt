# opspace_core: the controller's side. Eigen, yaml-cpp, spdlog; never SimTK.
add_library(opspace_core SHARED
  src/robot_description.cpp
  src/yaml_util.cpp
  src/robot_model.cpp
  src/json_writer.cpp
)
add_library(opspace::core ALIAS opspace_core)
target_include_directories(opspace_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(opspace_core PUBLIC Eigen3::Eigen yaml-cpp PRIVATE opspace_warnings)
