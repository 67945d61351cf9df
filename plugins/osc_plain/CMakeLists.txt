opspace_add_plugin(osc_plain SOURCES osc_plain.cpp)
