# The viewer (opspace run --visualize, opspace snapshot [--frames], the bench's pictures), driven by
# test_visual.py. Tests that need Xvfb exit 77 (CTest: skipped, with the reason) without it.
foreach(pair IN ITEMS snapshot_qz:SnapshotQz visualize_no_display:VisualizeNoDisplay
                      visualize_xvfb:VisualizeXvfb visual_keys:VisualKeys
                      snapshot_tools_missing:SnapshotToolsMissing bench_snapshots:BenchSnapshots
                      snapshot_frames:SnapshotFrames bench_pictures_signal:BenchPicturesSignal
                      visualizer_launcher:VisualizerLauncher)
  string(REPLACE ":" ";" pair ${pair})
  list(GET pair 0 name)
  list(GET pair 1 class)
  add_test(NAME visual_${name}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_visual.py ${class})
  set_tests_properties(visual_${name} PROPERTIES
    TIMEOUT 240
    SKIP_RETURN_CODE 77
    ENVIRONMENT "OPSPACE_EXE=$<TARGET_FILE:opspace>;VISUALTEST_DIR=${CMAKE_CURRENT_SOURCE_DIR}")
endforeach()
