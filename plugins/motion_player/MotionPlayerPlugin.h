// The motion player tool (section 7.3's animation sequences): a recorded
// walk played through the model in the viewer.
#pragma once

#include <QObject>

#include "reconsim/sdk/ToolPlugin.h"

namespace reconsim::motion_player {

class MotionPlayerPlugin : public QObject, public sdk::ToolPlugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID RECONSIM_TOOL_PLUGIN_IID FILE "motion_player.json")
  Q_INTERFACES(reconsim::sdk::ToolPlugin)

 public:
  QWidget* createToolWidget(sdk::ModelSession* session, QWidget* parent) override;
  int preferredDockArea() const override;
};

}  // namespace reconsim::motion_player
