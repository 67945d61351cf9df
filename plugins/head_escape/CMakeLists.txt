opspace_add_plugin(head_escape SOURCES head_escape.cpp)
