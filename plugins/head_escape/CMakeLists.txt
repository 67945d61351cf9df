opspace_add_plugin(head_escape SOURCES head_escape.cpp register.cpp TESTS test_head_escape.cpp)
