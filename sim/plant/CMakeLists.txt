# opspace_plant: the Simbody plant (the reference) and the MuJoCo one behind makePlant.
add_library(opspace_plant STATIC
  src/plant.cpp
  src/puma_system.cpp
  src/armature_force.cpp
  src/chain_dynamics.cpp
  src/joint_friction.cpp
  src/rotor_coupler.cpp
  src/engine.cpp
  src/mujoco_model.cpp
  src/mujoco_plant.cpp
)
add_library(opspace::plant ALIAS opspace_plant)
target_include_directories(opspace_plant PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
# SYSTEM: Simbody's own headers are not held to our warning flags.
target_include_directories(opspace_plant SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
target_link_libraries(opspace_plant PUBLIC opspace_math
                      PRIVATE ${Simbody_LIBRARIES} opspace_warnings)
# MuJoCo 2.2.2, the second engine (Debian: libmujoco-dev). Its CMake package names a folder that
# Debian does not ship (/usr/include/libqhull_r), so header and library are found directly.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(MUJOCO_LIBRARY mujoco REQUIRED)
target_include_directories(opspace_plant SYSTEM PRIVATE ${MUJOCO_INCLUDE_DIR})
target_link_libraries(opspace_plant PRIVATE ${MUJOCO_LIBRARY})
target_compile_options(opspace_plant PRIVATE -UNDEBUG)
