#include "PlotMakerPlugin.h"

#include "PlotMakerWidget.h"

namespace reconsim::plot_maker {

QWidget* PlotMakerPlugin::createToolWidget(sdk::ModelSession* session, QWidget* parent) {
  return new PlotMakerWidget(session, parent);
}

int PlotMakerPlugin::preferredDockArea() const {
  // Beside the viewer, so that a plot and the model it comes from are seen together
  // while the sliders move.
  return Qt::RightDockWidgetArea;
}

}  // namespace reconsim::plot_maker
