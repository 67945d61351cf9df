opspace_add_plugin(elbow_escape SOURCES elbow_escape.cpp register.cpp TESTS test_elbow_escape.cpp)
