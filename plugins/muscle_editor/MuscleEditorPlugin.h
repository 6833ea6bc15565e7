// The muscle editor tool (section 3.3 of the dissertation).
#pragma once

#include <QObject>

#include "reconsim/sdk/ToolPlugin.h"

namespace reconsim::muscle_editor {

class MuscleEditorPlugin : public QObject, public sdk::ToolPlugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID RECONSIM_TOOL_PLUGIN_IID FILE "muscle_editor.json")
  Q_INTERFACES(reconsim::sdk::ToolPlugin)

 public:
  QWidget* createToolWidget(sdk::ModelSession* session, QWidget* parent) override;
  int preferredDockArea() const override;
};

}  // namespace reconsim::muscle_editor
