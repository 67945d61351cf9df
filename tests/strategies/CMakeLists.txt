# Strategy maths (detector, collapse) and what compares strategies, tested directly: the plugins'
# classes (row_collapse, svd_collapse and osc_plain, the reference) are compiled in. Each
# strategy's own test is next to it (plugins/<name>/test_<name>.cpp) and shares this fixture.
# Loading the plugins by name through the host is tested elsewhere.
# The three classes are compiled once (an object library) for the three programs below.
set(STRATEGY_TEST_INCLUDES ${PROJECT_SOURCE_DIR}/plugins/row_collapse
  ${PROJECT_SOURCE_DIR}/plugins/svd_collapse ${PROJECT_SOURCE_DIR}/plugins/osc_plain)
add_library(strategy_test_classes OBJECT
  ${PROJECT_SOURCE_DIR}/plugins/row_collapse/row_collapse.cpp
  ${PROJECT_SOURCE_DIR}/plugins/svd_collapse/svd_collapse.cpp
  ${PROJECT_SOURCE_DIR}/plugins/osc_plain/osc_plain.cpp)
target_link_libraries(strategy_test_classes PRIVATE opspace_config opspace_warnings)
target_include_directories(strategy_test_classes PRIVATE ${STRATEGY_TEST_INCLUDES})
set(STRATEGY_TEST_SOURCES $<TARGET_OBJECTS:strategy_test_classes>)

opspace_add_test(test_strategies
  SOURCES test_detector.cpp test_singular_rows.cpp test_equivalence.cpp ${STRATEGY_TEST_SOURCES}
  LIBS opspace_config)
target_include_directories(test_strategies PRIVATE ${STRATEGY_TEST_INCLUDES})

# Its own program: the counting operator new applies to the whole process.
opspace_add_test(test_strategies_alloc SOURCES test_alloc.cpp ${STRATEGY_TEST_SOURCES}
  LIBS opspace_config opspace_alloc_counter)
target_include_directories(test_strategies_alloc PRIVATE ${STRATEGY_TEST_INCLUDES})

# The host's Section 8 order (opspace_runner's runControlCycle) with the strategies compiled in,
# and once end to end through the closed loop (which loads the plugins from the build tree).
opspace_add_test(test_reanchor SOURCES test_reanchor.cpp ${STRATEGY_TEST_SOURCES}
  LIBS opspace_runner)
target_include_directories(test_reanchor PRIVATE ${STRATEGY_TEST_INCLUDES})
# Its own program: no strategy compiled in beside the loaded plugin libraries.
opspace_add_test(test_reanchor_loop SOURCES test_reanchor_loop.cpp LIBS opspace_runner)
add_dependencies(test_reanchor_loop opspace_row_collapse opspace_wrist_escape)
