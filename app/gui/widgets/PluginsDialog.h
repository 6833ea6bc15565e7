// Help > Plugins: every plugin found, loaded or refused (name, file, reason), and
// the problems reported at the plugin boundary since start.
#pragma once

#include <QDialog>

namespace reconsim::gui {

class PluginRegistry;

class PluginsDialog : public QDialog {
  Q_OBJECT

 public:
  PluginsDialog(const PluginRegistry& registry, const QStringList& searchPath,
                QWidget* parent = nullptr);
};

}  // namespace reconsim::gui
