opspace_add_test(test_plant SOURCES test_plant.cpp LIBS opspace_sim)
opspace_add_test(test_plant_vs_model SOURCES test_plant_vs_model.cpp LIBS opspace_sim)
# Internal (sim/src) pieces against Simbody itself: includes Simbody, so never with NDEBUG.
opspace_add_test(test_chain_dynamics SOURCES test_chain_dynamics.cpp
                 LIBS opspace_sim ${Simbody_LIBRARIES})
target_include_directories(test_chain_dynamics PRIVATE ${CMAKE_SOURCE_DIR}/sim/src)
target_include_directories(test_chain_dynamics SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
target_compile_options(test_chain_dynamics PRIVATE -UNDEBUG)
