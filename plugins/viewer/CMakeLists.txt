reconsim_add_plugin(reconsim_viewer
  SOURCES ViewerPlugin.cpp ViewerPlugin.h ViewerWidget.cpp ViewerWidget.h
          CoordinatePanel.cpp CoordinatePanel.h viewer.json
  LIBRARIES VTK::GUISupportQt VTK::RenderingOpenGL2 VTK::RenderingCore VTK::InteractionStyle
            VTK::InteractionWidgets VTK::CommonCore
  OUTPUT_DIRECTORY ${RECONSIM_PLUGIN_OUTPUT_DIR}
  INSTALL_DESTINATION ${RECONSIM_INSTALL_PLUGINDIR})
vtk_module_autoinit(TARGETS reconsim_viewer MODULES
  VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingCore VTK::GUISupportQt
  VTK::InteractionWidgets)
