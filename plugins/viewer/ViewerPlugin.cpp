#include "ViewerPlugin.h"

#include "ViewerWidget.h"

namespace reconsim::viewer {

QWidget* ViewerPlugin::createToolWidget(sdk::ModelSession* session, QWidget* parent) {
  return new ViewerWidget(session, parent);
}

int ViewerPlugin::preferredDockArea() const {
  return Qt::RightDockWidgetArea;
}

}  // namespace reconsim::viewer
