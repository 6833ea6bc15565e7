#include "gui/widgets/PluginsDialog.h"

#include <QDialogButtonBox>
#include <QHeaderView>
#include <QLabel>
#include <QPlainTextEdit>
#include <QTableWidget>
#include <QVBoxLayout>

#include "common/PluginRegistry.h"
#include "gui/logic/ProblemLog.h"

namespace reconsim::gui {

PluginsDialog::PluginsDialog(const PluginRegistry& registry, const QStringList& searchPath,
                             QWidget* parent)
    : QDialog(parent) {
  setObjectName(QStringLiteral("pluginsDialog"));
  setWindowTitle(tr("Plugins"));
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(new QLabel(tr("Searched: %1").arg(searchPath.join(QStringLiteral(", ")))));
  auto* table = new QTableWidget(static_cast<int>(registry.plugins().size()), 5, this);
  table->setObjectName(QStringLiteral("pluginTable"));
  table->setHorizontalHeaderLabels(
      {tr("Name"), tr("Version"), tr("API"), tr("Status"), tr("File")});
  int row = 0;
  for (const PluginRecord& r : registry.plugins()) {
    const QString status = r.loaded ? tr("loaded") : tr("refused: %1").arg(r.reason);
    const QStringList cells{r.name, r.version, r.apiVersion, status, r.file};
    for (int c = 0; c < cells.size(); ++c) {
      auto* item = new QTableWidgetItem(cells[c]);
      item->setToolTip(c == 0 ? r.description : cells[c]);
      table->setItem(row, c, item);
    }
    ++row;
  }
  table->horizontalHeader()->setStretchLastSection(true);
  table->resizeColumnsToContents();
  layout->addWidget(table);
  if (!ProblemLog::instance().entries().isEmpty()) {
    layout->addWidget(new QLabel(tr("Problems reported by tools:")));
    auto* problems = new QPlainTextEdit(ProblemLog::instance().entries().join('\n'), this);
    problems->setReadOnly(true);
    layout->addWidget(problems);
  }
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  layout->addWidget(buttons);
  resize(900, 360);
}

}  // namespace reconsim::gui
