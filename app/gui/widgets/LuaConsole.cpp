#include "gui/widgets/LuaConsole.h"

#include <QFontDatabase>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include "gui/logic/DocumentScript.h"
#include "gui/logic/DocumentSession.h"
#include "gui/logic/Workspace.h"

namespace reconsim::gui {

namespace {
constexpr double kConsoleTimeoutSeconds = 10;
}

LuaConsole::LuaConsole(Workspace* workspace, QWidget* parent)
    : QWidget(parent), workspace_(workspace) {
  setObjectName(QStringLiteral("luaConsole"));
  auto* layout = new QVBoxLayout(this);
  output_ = new QPlainTextEdit(this);
  output_->setObjectName(QStringLiteral("consoleOutput"));
  output_->setReadOnly(true);
  output_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  input_ = new QPlainTextEdit(this);
  input_->setObjectName(QStringLiteral("consoleInput"));
  input_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  input_->setPlaceholderText(
      tr("local m = require(\"reconsim\").document()  -- the open model; edits are undoable\n"
         "m:lengthen_tendon(\"SOL\", 0.01)  print(m:muscle(\"SOL\"):force())"));
  input_->setMaximumHeight(110);
  auto* runButton = new QPushButton(tr("Run (Ctrl+Return)"), this);
  runButton->setObjectName(QStringLiteral("consoleRun"));
  runButton->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Return));
  connect(runButton, &QPushButton::clicked, this, [this] {
    const QString code = input_->toPlainText();
    if (code.trimmed().isEmpty()) return;
    appendOutput(QStringLiteral("> ") + code);
    appendOutput(run(code));
  });
  layout->addWidget(output_);
  layout->addWidget(input_);
  layout->addWidget(runButton);
}

QString LuaConsole::run(const QString& code) {
  DocumentSession* d = workspace_->current();
  if (!d) return tr("no model is open");
  const DocumentScriptRun result = runScriptCodeOnDocument(
      *d, code, files_.path() + QStringLiteral("/out"), kConsoleTimeoutSeconds);
  QString text = result.printed;
  if (!result.ok) text += result.error;
  return text.trimmed();
}

void LuaConsole::appendOutput(const QString& text) {
  if (!text.isEmpty()) output_->appendPlainText(text);
}

QString LuaConsole::output() const {
  return output_->toPlainText();
}

}  // namespace reconsim::gui
