opspace_add_plugin(joint_fallback SOURCES joint_fallback.cpp register.cpp
                   TESTS test_joint_fallback.cpp)
