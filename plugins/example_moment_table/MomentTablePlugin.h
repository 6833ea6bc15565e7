// An example tool: a table of every muscle's moment arm about a chosen
// coordinate, updated live with the pose. It uses only the installed SDK.
#pragma once

#include <reconsim/sdk/ToolPlugin.h>

#include <QObject>

namespace moment_table {

class MomentTablePlugin : public QObject, public reconsim::sdk::ToolPlugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID RECONSIM_TOOL_PLUGIN_IID FILE "moment_table.json")
  Q_INTERFACES(reconsim::sdk::ToolPlugin)

 public:
  QWidget* createToolWidget(reconsim::sdk::ModelSession* session, QWidget* parent) override;
  int preferredDockArea() const override;
};

}  // namespace moment_table
