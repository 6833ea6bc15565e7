reconsim_add_plugin(reconsim_osteotomy
  SOURCES OsteotomyPlugin.cpp OsteotomyPlugin.h OsteotomyWidget.cpp OsteotomyWidget.h
          OsteotomyAnalysis.cpp OsteotomyAnalysis.h OsteotomyPreview.cpp OsteotomyPreview.h
          osteotomy.json
  OUTPUT_DIRECTORY ${RECONSIM_PLUGIN_OUTPUT_DIR}
  INSTALL_DESTINATION ${RECONSIM_INSTALL_PLUGINDIR})
