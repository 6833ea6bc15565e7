reconsim_add_plugin(reconsim_joint_editor
  SOURCES JointEditorPlugin.cpp JointEditorPlugin.h JointEditorWidget.cpp JointEditorWidget.h
          JointEditorLogic.cpp JointEditorLogic.h SplineView.cpp SplineView.h joint_editor.json
  OUTPUT_DIRECTORY ${RECONSIM_PLUGIN_OUTPUT_DIR}
  INSTALL_DESTINATION ${RECONSIM_INSTALL_PLUGINDIR})
