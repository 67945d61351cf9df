opspace_add_plugin(svd_collapse SOURCES svd_collapse.cpp register.cpp)
