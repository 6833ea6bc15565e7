// The interface a tool plugin implements (Qt's Plug & Paint pattern): a QObject
// plugin with Q_PLUGIN_METADATA(IID RECONSIM_TOOL_PLUGIN_IID FILE "tool.json"),
// where tool.json holds
//   { "id": "viewer", "name": "Model viewer", "version": "1.0.0",
//     "api_version": "1.0", "description": "..." }
// The host reads that metadata before it loads the library and refuses a plugin
// whose api_version has another major number than kApiMajor, or a minor number
// above kApiMinor (SdkVersion.h says why).
#pragma once

#include <QtPlugin>

#include "reconsim/sdk/SdkVersion.h"

class QWidget;

namespace reconsim::sdk {

class ModelSession;

class ToolPlugin {
 public:
  virtual ~ToolPlugin() = default;

  // The tool's window (the host puts it in a dock). `session` outlives the widget;
  // the widget keeps its own state and talks to the model only through `session`.
  // Called once, after the host has a QApplication.
  virtual QWidget* createToolWidget(ModelSession* session, QWidget* parent) = 0;

  // Where the tool would like its dock (Qt::DockWidgetArea as int, to keep this
  // header free of QtWidgets). A hint only: the ReconSim host opens every tool as a
  // tab of one dock area beside the viewer; the user may move it, and the host
  // restores that.
  virtual int preferredDockArea() const = 0;
};

}  // namespace reconsim::sdk

Q_DECLARE_INTERFACE(reconsim::sdk::ToolPlugin, RECONSIM_TOOL_PLUGIN_IID)
