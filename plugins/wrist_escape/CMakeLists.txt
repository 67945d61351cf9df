opspace_add_plugin(wrist_escape SOURCES wrist_escape.cpp)
