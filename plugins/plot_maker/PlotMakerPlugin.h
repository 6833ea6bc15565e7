// The plot maker tool (section 3.3's "plot maker", Figure 4.23): curves of a
// muscle quantity over one coordinate's range, kept as snapshots across edits.
#pragma once

#include <QObject>

#include "reconsim/sdk/ToolPlugin.h"

namespace reconsim::plot_maker {

class PlotMakerPlugin : public QObject, public sdk::ToolPlugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID RECONSIM_TOOL_PLUGIN_IID FILE "plot_maker.json")
  Q_INTERFACES(reconsim::sdk::ToolPlugin)

 public:
  QWidget* createToolWidget(sdk::ModelSession* session, QWidget* parent) override;
  int preferredDockArea() const override;
};

}  // namespace reconsim::plot_maker
