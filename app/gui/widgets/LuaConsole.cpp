#include "gui/widgets/LuaConsole.h"

#include <fcntl.h>
#include <unistd.h>

#include <QFile>
#include <QFontDatabase>
#include <QKeyEvent>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QTemporaryDir>
#include <QVBoxLayout>
#include <cstdio>

#include "gui/logic/DocumentSession.h"
#include "gui/logic/Workspace.h"
#include "io/ModelWriter.h"
#include "script/ScriptRunner.h"

namespace reconsim::gui {

namespace {

// Lua's print writes to the process's stdout: for the length of a run it goes
// to a file, which is then shown.
class CapturedStdout {
 public:
  explicit CapturedStdout(const QString& path) {
    std::fflush(stdout);
    saved_ = ::dup(STDOUT_FILENO);
    const int fd = ::open(path.toLocal8Bit().constData(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    if (fd >= 0) {
      ::dup2(fd, STDOUT_FILENO);
      ::close(fd);
    }
  }
  ~CapturedStdout() {
    std::fflush(stdout);
    if (saved_ >= 0) {
      ::dup2(saved_, STDOUT_FILENO);
      ::close(saved_);
    }
  }

 private:
  int saved_ = -1;
};

}  // namespace

LuaConsole::LuaConsole(Workspace* workspace, QWidget* parent)
    : QWidget(parent), workspace_(workspace) {
  setObjectName(QStringLiteral("luaConsole"));
  auto* layout = new QVBoxLayout(this);
  output_ = new QPlainTextEdit(this);
  output_->setReadOnly(true);
  output_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  input_ = new QPlainTextEdit(this);
  input_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  input_->setPlaceholderText(
      tr("local m = require(\"reconsim\").load_default()  -- the current model\n"
         "print(m:muscle(\"SOL\"):force())"));
  input_->setMaximumHeight(110);
  auto* runButton = new QPushButton(tr("Run (Ctrl+Return)"), this);
  runButton->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Return));
  connect(runButton, &QPushButton::clicked, this, [this] {
    const QString code = input_->toPlainText();
    if (code.trimmed().isEmpty()) return;
    output_->appendPlainText(QStringLiteral("> ") + code);
    output_->appendPlainText(run(code));
  });
  layout->addWidget(output_);
  layout->addWidget(input_);
  layout->addWidget(runButton);
}

QString LuaConsole::run(const QString& code) {
  DocumentSession* d = workspace_->current();
  if (!d) return tr("no model is open");
  QTemporaryDir scratch;
  try {
    save_model(d->model(), scratch.path().toStdString(), "model", true);
  } catch (const std::exception& error) {
    return QString::fromUtf8(error.what());
  }
  ScriptOptions options;
  options.output_dir = (scratch.path() + QStringLiteral("/out")).toStdString();
  options.read_dirs = {d->modelFolder().toStdString(), scratch.path().toStdString()};
  options.default_model = (scratch.path() + QStringLiteral("/model.jnt")).toStdString();
  options.timeout_seconds = 10;
  const QString printed = scratch.path() + QStringLiteral("/printed.txt");
  ScriptResult result;
  {
    CapturedStdout capture(printed);
    result = ScriptRunner(options).run_string(code.toStdString(), "=console");
  }
  QFile file(printed);
  QString text = file.open(QIODevice::ReadOnly) ? QString::fromUtf8(file.readAll()) : QString();
  if (!result.ok) text += QString::fromStdString(result.error);
  return text.trimmed();
}

}  // namespace reconsim::gui
