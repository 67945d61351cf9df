opspace_add_plugin(wrist_escape SOURCES wrist_escape.cpp register.cpp TESTS test_wrist_escape.cpp)
