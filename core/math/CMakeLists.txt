# opspace_math: the robot model, OSC maths, collapse, trajectories, SO(3). Eigen only.
opspace_add_layer(math PUBLIC_LIBS Eigen3::Eigen)

# Counting operator new for programs that report heap allocations per cycle (not under ASan,
# which must keep its own allocator). PUBLIC: the tests' allocation checks know it is off.
add_library(opspace_alloc_counter OBJECT alloc/replace_new.cpp)
target_link_libraries(opspace_alloc_counter PUBLIC opspace_math PRIVATE opspace_warnings)
if(OPSPACE_SANITIZE)
  target_compile_definitions(opspace_alloc_counter PUBLIC OPSPACE_NO_REPLACE_NEW)
endif()
