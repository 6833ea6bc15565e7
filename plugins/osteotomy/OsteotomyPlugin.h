// The osteotomy tool: the bone-cutting tool section 3.4 of the
// dissertation names, "to orient a cutting plane in order to cut and reposition
// sections of bone".
#pragma once

#include <QObject>

#include "reconsim/sdk/ToolPlugin.h"

namespace reconsim::osteotomy {

class OsteotomyPlugin : public QObject, public sdk::ToolPlugin {
  Q_OBJECT
  Q_PLUGIN_METADATA(IID RECONSIM_TOOL_PLUGIN_IID FILE "osteotomy.json")
  Q_INTERFACES(reconsim::sdk::ToolPlugin)

 public:
  QWidget* createToolWidget(sdk::ModelSession* session, QWidget* parent) override;
  int preferredDockArea() const override;
};

}  // namespace reconsim::osteotomy
