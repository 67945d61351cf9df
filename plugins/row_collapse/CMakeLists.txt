opspace_add_plugin(row_collapse SOURCES row_collapse.cpp register.cpp)
