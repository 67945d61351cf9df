opspace_add_plugin(dls SOURCES dls.cpp)
