// The graphical host's entry point: `reconsim [gui] [MODEL...] [options]`.
#pragma once

#include <QApplication>

#include "gui/GuiOptions.h"

namespace reconsim::gui {

// Runs the main window until it closes; returns the exit status. Prints a clear
// message and returns 1 when there is no display to open a window on.
int runGui(int argc, char** argv);

// Must run before the QApplication is made: the OpenGL surface format the VTK
// widget needs, and the application's names for QSettings.
void prepareApplication();

// The application object of the host: an exception that escapes an event handler
// (a tool's slot called from the event loop) is reported, not fatal.
class HostApplication : public QApplication {
 public:
  HostApplication(int& argc, char** argv);
  bool notify(QObject* receiver, QEvent* event) override;
};

}  // namespace reconsim::gui
