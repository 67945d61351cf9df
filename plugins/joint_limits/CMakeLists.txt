opspace_add_plugin(joint_limits SOURCES joint_limits.cpp)
