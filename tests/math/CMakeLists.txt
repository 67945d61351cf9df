opspace_add_test(test_math SOURCES test_robot_model.cpp test_robot_description.cpp test_trajectory.cpp test_ik.cpp test_spd_inverse.cpp test_sigma_min_tracker.cpp LIBS opspace_config opspace_alloc_counter)
# The model against Orocos KDL (liborocos-kdl-dev, scripts/deps), an independent implementation.
find_package(orocos_kdl REQUIRED)
opspace_add_test(test_model_vs_kdl SOURCES test_model_vs_kdl.cpp LIBS opspace_config ${orocos_kdl_LIBRARIES})
target_include_directories(test_model_vs_kdl SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
