#include "JointEditorPlugin.h"

#include <QScrollArea>

#include "JointEditorWidget.h"

namespace reconsim::joint_editor {

namespace {
constexpr QSize kMinimumDockSize(40, 40);  // pixels
}  // namespace

QWidget* JointEditorPlugin::createToolWidget(sdk::ModelSession* session, QWidget* parent) {
  // In a scroll area, so that the dock can be small beside the viewer.
  auto* scroll = new QScrollArea(parent);
  scroll->setObjectName(QStringLiteral("jointEditorScroll"));
  scroll->setWidgetResizable(true);
  // Its own minimum, not the editor's: a small dock must not force the window wider.
  scroll->setMinimumSize(kMinimumDockSize);
  scroll->setWidget(new JointEditorWidget(session, scroll));
  return scroll;
}

int JointEditorPlugin::preferredDockArea() const {
  return Qt::LeftDockWidgetArea;
}

}  // namespace reconsim::joint_editor
