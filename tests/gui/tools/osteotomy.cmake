# The osteotomy tool (plugins/osteotomy) in the host.
reconsim_gui_test(test_gui_osteotomy OsteotomyToolTest.cpp
  defaultPlaneCrossesFemurAndShowsWhatMoves femoralDerotationMovesKneeAndMuscles
  badPlaneIsReportedWithoutEdit)
add_dependencies(test_gui_osteotomy reconsim_osteotomy)
