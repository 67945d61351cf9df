# Closed-loop checks of the paper's claims on the ideal scenarios (exact model, no noise or
# friction): the strategies against the plant, not against themselves.
opspace_add_test(test_paper_paths SOURCES test_paper_paths.cpp LIBS opspace_runner opspace_alloc_counter)
add_dependencies(test_paper_paths opspace_osc_plain opspace_row_collapse opspace_wrist_escape
                 opspace_head_escape opspace_elbow_escape)
