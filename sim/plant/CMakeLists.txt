# The plant: the engine interface (opspace_plant_api: engine.hpp, plant.hpp, the friction law),
# the Simbody plant (the reference) and the MuJoCo one, each a static library and a module.
#   opspace_plant          both engines linked in, behind makePlant (tests, benchmarks)
#   opspace_plant_modules  makePlant that loads opspace_{simbody,mujoco}_engine.so (the program)
add_library(opspace_plant_api STATIC src/engine_name.cpp src/friction_law.cpp)
target_include_directories(opspace_plant_api PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(opspace_plant_api PUBLIC opspace_math PRIVATE opspace_warnings)

add_library(opspace_plant_simbody STATIC
  src/plant.cpp
  src/puma_system.cpp
  src/armature_force.cpp
  src/chain_dynamics.cpp
  src/joint_friction.cpp
  src/rotor_coupler.cpp
  src/simbody_engine.cpp
)
# SYSTEM: Simbody's own headers are not held to our warning flags.
target_include_directories(opspace_plant_simbody SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
target_link_libraries(opspace_plant_simbody PUBLIC opspace_plant_api
                      PRIVATE ${Simbody_LIBRARIES} opspace_warnings)
target_compile_options(opspace_plant_simbody PRIVATE -UNDEBUG)

# MuJoCo 2.2.2, the second engine (Debian: libmujoco-dev). Its CMake package names a folder that
# Debian does not ship (/usr/include/libqhull_r), so header and library are found directly.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(MUJOCO_LIBRARY mujoco REQUIRED)
add_library(opspace_plant_mujoco STATIC src/mujoco_model.cpp src/mujoco_plant.cpp)
target_include_directories(opspace_plant_mujoco SYSTEM PRIVATE ${MUJOCO_INCLUDE_DIR})
target_link_libraries(opspace_plant_mujoco PUBLIC opspace_plant_api
                      PRIVATE ${MUJOCO_LIBRARY} opspace_warnings)
target_compile_options(opspace_plant_mujoco PRIVATE -UNDEBUG)

add_library(opspace_plant STATIC src/engine.cpp)
add_library(opspace::plant ALIAS opspace_plant)
target_link_libraries(opspace_plant PUBLIC opspace_plant_api opspace_plant_simbody
                      opspace_plant_mujoco PRIVATE opspace_warnings)

opspace_add_module(simbody_engine SOURCES src/simbody_module.cpp LIBS opspace_plant_simbody)
opspace_add_module(mujoco_engine SOURCES src/mujoco_module.cpp LIBS opspace_plant_mujoco)

add_library(opspace_plant_modules OBJECT src/engine_modules.cpp)
target_link_libraries(opspace_plant_modules PUBLIC opspace_plant_api opspace_modules
                      PRIVATE opspace_warnings)
