#include "OsteotomyPlugin.h"

#include <QScrollArea>

#include "OsteotomyWidget.h"

namespace reconsim::osteotomy {

namespace {
constexpr QSize kMinimumDockSize(40, 40);  // pixels
}  // namespace

QWidget* OsteotomyPlugin::createToolWidget(sdk::ModelSession* session, QWidget* parent) {
  // In a scroll area, so that the dock can be small beside the viewer.
  auto* scroll = new QScrollArea(parent);
  scroll->setObjectName(QStringLiteral("osteotomyScroll"));
  scroll->setWidgetResizable(true);
  // Its own minimum, not the tool's: a small dock must not force the window wider.
  scroll->setMinimumSize(kMinimumDockSize);
  scroll->setWidget(new OsteotomyWidget(session, scroll));
  return scroll;
}

int OsteotomyPlugin::preferredDockArea() const {
  // Beside the editors: the right column (plot maker above the viewer) has no height
  // to spare for a third dock in a 1000 x 700 window.
  return Qt::LeftDockWidgetArea;
}

}  // namespace reconsim::osteotomy
