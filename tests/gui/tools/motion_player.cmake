# The motion player tool (plugins/motion_player) in the host: the walk of ../shared/data
# (its tests skip when that is absent) and small motions written by the test.
reconsim_gui_test(test_gui_motion_player MotionPlayerTest.cpp
  scrubbingSetsMappedClampedPose playAdvancesByWallClockTimesSpeedAndPauseStops
  loopWrapsAndNoLoopStopsAtTheEnd badMappingShowsItsLineAndKeepsTheOld
  malformedMotionShowsFileAndLine motionOfAnotherModelWaitsForItsMapping
  viewerDrawsThePlayedPose)
add_dependencies(test_gui_motion_player reconsim_motion_player)
