#include "MomentTablePlugin.h"

#include "MomentTableWidget.h"

namespace moment_table {

QWidget* MomentTablePlugin::createToolWidget(reconsim::sdk::ModelSession* session,
                                             QWidget* parent) {
  return new MomentTableWidget(session, parent);
}

int MomentTablePlugin::preferredDockArea() const {
  return Qt::BottomDockWidgetArea;
}

}  // namespace moment_table
