# The shared maths of core potential_util and joint_range; each potential plugin's own test is
# next to it (plugins/<name>/test_<name>.cpp) and shares potential_fixture.hpp.
# opspace_alloc_counter counts every operator new.
opspace_add_test(test_potentials SOURCES test_potential_util.cpp test_joint_range.cpp
  LIBS opspace_config opspace_alloc_counter)
