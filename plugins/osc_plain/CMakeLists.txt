opspace_add_plugin(osc_plain SOURCES osc_plain.cpp register.cpp TESTS test_osc_plain.cpp)
