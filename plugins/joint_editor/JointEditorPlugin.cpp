#include "JointEditorPlugin.h"

#include <QScrollArea>

#include "JointEditorWidget.h"
#include "reconsim/sdk/ToolWidgets.h"

namespace reconsim::joint_editor {

QWidget* JointEditorPlugin::createToolWidget(sdk::ModelSession* session, QWidget* parent) {
  // In a scroll area, so that the dock can be small beside the viewer.
  QScrollArea* scroll = sdk::newToolScrollArea(QStringLiteral("jointEditorScroll"), parent);
  scroll->setWidget(new JointEditorWidget(session, scroll));
  return scroll;
}

int JointEditorPlugin::preferredDockArea() const {
  return Qt::LeftDockWidgetArea;
}

}  // namespace reconsim::joint_editor
