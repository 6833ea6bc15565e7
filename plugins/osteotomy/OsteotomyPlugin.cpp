#include "OsteotomyPlugin.h"

#include <QScrollArea>

#include "OsteotomyWidget.h"
#include "reconsim/sdk/ToolWidgets.h"

namespace reconsim::osteotomy {

QWidget* OsteotomyPlugin::createToolWidget(sdk::ModelSession* session, QWidget* parent) {
  // In a scroll area, so that the dock can be small beside the viewer.
  QScrollArea* scroll = sdk::newToolScrollArea(QStringLiteral("osteotomyScroll"), parent);
  scroll->setWidget(new OsteotomyWidget(session, scroll));
  return scroll;
}

int OsteotomyPlugin::preferredDockArea() const {
  // Beside the editors: the right column (plot maker above the viewer) has no height
  // to spare for a third dock in a 1000 x 700 window.
  return Qt::LeftDockWidgetArea;
}

}  // namespace reconsim::osteotomy
