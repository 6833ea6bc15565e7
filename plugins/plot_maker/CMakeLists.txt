# The plot maker tool (section 3.3): PlotChart's VTK chart in a Qt widget.
reconsim_add_plugin(reconsim_plot_maker
  SOURCES PlotMakerPlugin.cpp PlotMakerPlugin.h PlotMakerWidget.cpp PlotMakerWidget.h
          PlotSpecPanel.cpp PlotSpecPanel.h PlotChartView.cpp PlotChartView.h
          CurveReadout.cpp CurveReadout.h plot_maker.json
  LIBRARIES VTK::GUISupportQt VTK::ViewsContext2D VTK::ChartsCore
            VTK::RenderingContext2D VTK::RenderingContextOpenGL2 VTK::RenderingOpenGL2
            VTK::RenderingCore VTK::CommonCore
  OUTPUT_DIRECTORY ${RECONSIM_PLUGIN_OUTPUT_DIR}
  INSTALL_DESTINATION ${RECONSIM_INSTALL_PLUGINDIR})
vtk_module_autoinit(TARGETS reconsim_plot_maker MODULES
  VTK::RenderingOpenGL2 VTK::RenderingContextOpenGL2 VTK::RenderingCore VTK::GUISupportQt)
