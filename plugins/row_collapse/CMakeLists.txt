# The shared strategy fixture makes osc_plain (the reference) too: its source in the test.
opspace_add_plugin(row_collapse SOURCES row_collapse.cpp register.cpp
                   TESTS test_row_collapse.cpp ../osc_plain/osc_plain.cpp)
