#include "MotionPlayerPlugin.h"

#include "MotionPlayerWidget.h"

namespace reconsim::motion_player {

QWidget* MotionPlayerPlugin::createToolWidget(sdk::ModelSession* session, QWidget* parent) {
  // Not in a scroll area: a transport bar that must be scrolled to reach Play is no use,
  // and the widget's minimum is small (the mapping text scrolls itself).
  return new MotionPlayerWidget(session, parent);
}

int MotionPlayerPlugin::preferredDockArea() const {
  // Below the viewer, like a video player's transport bar.
  return Qt::BottomDockWidgetArea;
}

}  // namespace reconsim::motion_player
