opspace_add_plugin(joint_limits SOURCES joint_limits.cpp register.cpp
                   TESTS test_joint_limits.cpp)
