opspace_add_test(test_plant SOURCES test_plant.cpp LIBS opspace_sim)
opspace_add_test(test_plant_vs_model SOURCES test_plant_vs_model.cpp LIBS opspace_sim)
# Internal (sim/src) pieces against Simbody itself: includes Simbody, so never with NDEBUG.
opspace_add_test(test_chain_mass_matrix SOURCES test_chain_mass_matrix.cpp
                 LIBS opspace_sim ${Simbody_LIBRARIES})
target_include_directories(test_chain_mass_matrix PRIVATE ${CMAKE_SOURCE_DIR}/sim/src)
target_include_directories(test_chain_mass_matrix SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
target_compile_options(test_chain_mass_matrix PRIVATE -UNDEBUG)
