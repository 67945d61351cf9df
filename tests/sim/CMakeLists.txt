opspace_add_test(test_plant SOURCES test_plant.cpp LIBS opspace_sim)
opspace_add_test(test_plant_vs_model SOURCES test_plant_vs_model.cpp LIBS opspace_sim)
