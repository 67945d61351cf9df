opspace_add_test(test_plant SOURCES test_plant.cpp LIBS opspace_plant opspace_config)
opspace_add_test(test_plant_vs_model SOURCES test_plant_vs_model.cpp LIBS opspace_plant opspace_config)
opspace_add_test(test_cross_engine SOURCES test_cross_engine.cpp LIBS opspace_plant opspace_config)
opspace_add_test(test_cross_engine_run SOURCES test_cross_engine_run.cpp LIBS opspace_runner)
add_dependencies(test_cross_engine_run opspace_row_collapse opspace_wrist_escape
                 opspace_head_escape opspace_elbow_escape)
opspace_add_test(test_engine_bench SOURCES test_engine_bench.cpp LIBS opspace_runner)
add_dependencies(test_engine_bench opspace_osc_plain)
# Internal (sim/plant/src) pieces against Simbody itself: includes Simbody, so never with NDEBUG.
opspace_add_test(test_chain_dynamics SOURCES test_chain_dynamics.cpp
                 LIBS opspace_plant opspace_config ${Simbody_LIBRARIES})
target_include_directories(test_chain_dynamics PRIVATE ${CMAKE_SOURCE_DIR}/sim/plant/src)
target_include_directories(test_chain_dynamics SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
target_compile_options(test_chain_dynamics PRIVATE -UNDEBUG)
