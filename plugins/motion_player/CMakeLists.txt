# The motion player tool (section 7.3's animation sequences): plays a
# recorded .mot/.sto through the session's model. Logic in MotionPlayback, no widgets.
reconsim_add_plugin(reconsim_motion_player
  SOURCES MotionPlayerPlugin.cpp MotionPlayerPlugin.h MotionPlayerWidget.cpp
          MotionPlayerWidget.h MotionPlayback.cpp MotionPlayback.h motion_player.json
  OUTPUT_DIRECTORY ${RECONSIM_PLUGIN_OUTPUT_DIR}
  INSTALL_DESTINATION ${RECONSIM_INSTALL_PLUGINDIR})
