// The joint editor tool (section 3.3 of the dissertation: the joint editor of
// Figure 3.5).
#pragma once

#include <QObject>

#include "reconsim/sdk/ToolPlugin.h"

namespace reconsim::joint_editor {

class JointEditorPlugin : public QObject, public sdk::ToolPlugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID RECONSIM_TOOL_PLUGIN_IID FILE "joint_editor.json")
  Q_INTERFACES(reconsim::sdk::ToolPlugin)

 public:
  QWidget* createToolWidget(sdk::ModelSession* session, QWidget* parent) override;
  int preferredDockArea() const override;
};

}  // namespace reconsim::joint_editor
