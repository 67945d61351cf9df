opspace_add_plugin(singular_escape SOURCES singular_escape.cpp register.cpp TESTS test_singular_escape.cpp)
