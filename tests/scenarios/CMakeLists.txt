# The shipped scenarios test what they claim (issue 12, section 2): closed-loop runs of the ideal
# variants, checked against the geometry of the path and the host detector.
opspace_add_test(test_scenarios SOURCES test_scenarios.cpp LIBS opspace_runner opspace_alloc_counter)
add_dependencies(test_scenarios opspace_osc_plain opspace_row_collapse opspace_wrist_escape
                 opspace_head_escape opspace_elbow_escape)
opspace_add_test(test_scenario_keys SOURCES test_scenario_keys.cpp LIBS opspace_config)
opspace_add_test(test_ur5e_scenarios SOURCES test_ur5e_scenarios.cpp LIBS opspace_config)
# Left out of the ASan suite (scripts/test-asan): numerical properties of the shipped scenarios,
# each a whole closed-loop run per scenario (about 4 min of ASan test time). Their code (the closed
# loop, the plant, the strategies and escapes loaded as plugins, the detector) runs under ASan in
# Scenarios.WristFeasible*, Scenarios.WristElbow*, Escapes.RestInside*, PaperPaths.* and
# ClosedLoop.*; all run in the Release suite.
opspace_asan_skip("numerical property of shipped scenarios" TESTS
                  Scenarios.StartAndStayInsideTheJointRanges
                  Scenarios.TwinsStayAwayFromEverySingularity
                  Scenarios.SingularOnesMeetTheirSingularityAndNeedItsLostDirection)
