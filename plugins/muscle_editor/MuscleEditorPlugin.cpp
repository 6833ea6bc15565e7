#include "MuscleEditorPlugin.h"

#include <QScrollArea>

#include "MuscleEditorWidget.h"
#include "reconsim/sdk/ToolWidgets.h"

namespace reconsim::muscle_editor {

QWidget* MuscleEditorPlugin::createToolWidget(sdk::ModelSession* session, QWidget* parent) {
  // In a scroll area, so that the dock can be small beside the viewer.
  QScrollArea* scroll = sdk::newToolScrollArea(QStringLiteral("muscleEditorScroll"), parent);
  scroll->setWidget(new MuscleEditorWidget(session, scroll));
  return scroll;
}

int MuscleEditorPlugin::preferredDockArea() const {
  return Qt::LeftDockWidgetArea;
}

}  // namespace reconsim::muscle_editor
