reconsim_add_plugin(reconsim_osteotomy
  SOURCES OsteotomyPlugin.cpp OsteotomyPlugin.h OsteotomyWidget.cpp OsteotomyWidget.h
          OsteotomyAnalysis.cpp OsteotomyAnalysis.h OsteotomyPreview.cpp OsteotomyPreview.h
          OsteotomyView3D.cpp OsteotomyView3D.h osteotomy.json
  LIBRARIES VTK::GUISupportQt VTK::RenderingOpenGL2 VTK::RenderingCore VTK::InteractionStyle
            VTK::InteractionWidgets VTK::CommonCore VTK::CommonTransforms
  OUTPUT_DIRECTORY ${RECONSIM_PLUGIN_OUTPUT_DIR}
  INSTALL_DESTINATION ${RECONSIM_INSTALL_PLUGINDIR})
vtk_module_autoinit(TARGETS reconsim_osteotomy MODULES
  VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingCore VTK::GUISupportQt
  VTK::InteractionWidgets)
