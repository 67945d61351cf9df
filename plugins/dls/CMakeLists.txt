opspace_add_plugin(dls SOURCES dls.cpp register.cpp TESTS test_dls.cpp)
