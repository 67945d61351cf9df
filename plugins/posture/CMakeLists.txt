opspace_add_plugin(posture SOURCES posture.cpp)
