reconsim_add_plugin(reconsim_muscle_editor
  SOURCES MuscleEditorPlugin.cpp MuscleEditorPlugin.h MuscleEditorWidget.cpp MuscleEditorWidget.h
          MuscleEditorLogic.cpp MuscleEditorLogic.h muscle_editor.json
  OUTPUT_DIRECTORY ${RECONSIM_PLUGIN_OUTPUT_DIR}
  INSTALL_DESTINATION ${RECONSIM_INSTALL_PLUGINDIR})
