// A test plugin whose slot throws on every pose change and whose widget throws
// from a mouse event: the host catches both at its boundary and reports them.
#pragma once

#include <QObject>

#include "reconsim/sdk/ToolPlugin.h"

class ThrowingPlugin : public QObject, public reconsim::sdk::ToolPlugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID RECONSIM_TOOL_PLUGIN_IID FILE "throwing.json")
  Q_INTERFACES(reconsim::sdk::ToolPlugin)

 public:
  QWidget* createToolWidget(reconsim::sdk::ModelSession* session, QWidget* parent) override;
  int preferredDockArea() const override { return 1; }  // Qt::LeftDockWidgetArea
};
