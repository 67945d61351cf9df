opspace_add_plugin(posture SOURCES posture.cpp register.cpp TESTS test_posture.cpp)
