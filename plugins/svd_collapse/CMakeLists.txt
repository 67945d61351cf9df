# The shared strategy fixture makes osc_plain (the reference) too: its source in the test.
opspace_add_plugin(svd_collapse SOURCES svd_collapse.cpp register.cpp
                   TESTS test_svd_collapse.cpp ../osc_plain/osc_plain.cpp)
