opspace_add_plugin(elbow_escape SOURCES elbow_escape.cpp)
