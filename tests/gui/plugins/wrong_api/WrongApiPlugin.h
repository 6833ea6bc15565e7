// A test plugin built against this SDK but claiming API 2.0 in its metadata: the
// host must refuse it from the metadata alone, without loading it.
#pragma once

#include <QObject>

#include "reconsim/sdk/ToolPlugin.h"

class WrongApiPlugin : public QObject, public reconsim::sdk::ToolPlugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID RECONSIM_TOOL_PLUGIN_IID FILE "wrong_api.json")
  Q_INTERFACES(reconsim::sdk::ToolPlugin)

 public:
  QWidget* createToolWidget(reconsim::sdk::ModelSession*, QWidget*) override;
  int preferredDockArea() const override { return 2; }
};
