#include "MuscleEditorPlugin.h"

#include <QScrollArea>

#include "MuscleEditorWidget.h"

namespace reconsim::muscle_editor {

namespace {
constexpr QSize kMinimumDockSize(40, 40);  // pixels
}  // namespace

QWidget* MuscleEditorPlugin::createToolWidget(sdk::ModelSession* session, QWidget* parent) {
  // In a scroll area, so that the dock can be small beside the viewer.
  auto* scroll = new QScrollArea(parent);
  scroll->setObjectName(QStringLiteral("muscleEditorScroll"));
  scroll->setWidgetResizable(true);
  // Its own minimum, not the editor's: a small dock must not force the window wider.
  scroll->setMinimumSize(kMinimumDockSize);
  scroll->setWidget(new MuscleEditorWidget(session, scroll));
  return scroll;
}

int MuscleEditorPlugin::preferredDockArea() const {
  return Qt::LeftDockWidgetArea;
}

}  // namespace reconsim::muscle_editor
