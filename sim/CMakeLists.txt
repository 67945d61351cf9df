# opspace_sim: the Simbody plant. Only this target includes SimTK headers (plant.hpp is SimTK-free).
add_library(opspace_sim STATIC
  src/plant.cpp
  src/puma_system.cpp
  src/joint_friction.cpp
  src/rotor_coupler.cpp
)
add_library(opspace::sim ALIAS opspace_sim)
target_include_directories(opspace_sim PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
# SYSTEM: Simbody's own headers are not held to our warning flags.
target_include_directories(opspace_sim SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
target_link_libraries(opspace_sim PUBLIC opspace_core PRIVATE ${Simbody_LIBRARIES} opspace_warnings)
# Debian's Simbody 3.7 changes class layout under NDEBUG (docs/toolchain.md): never define it here.
target_compile_options(opspace_sim PRIVATE -UNDEBUG)
