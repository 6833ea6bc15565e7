#include "WrongApiPlugin.h"

#include <cstdlib>

QWidget* WrongApiPlugin::createToolWidget(reconsim::sdk::ModelSession*, QWidget*) {
  // Never reached: the host refuses this plugin before loading it.
  std::abort();
}
