// Scripts > Lua console: Lua chunks run on a copy of the current model (as
// reconsim.load_default()) in the same sandbox as `reconsim run`, with what they
// print shown below. Each chunk runs in a fresh state: a console for trying the
// procedure API, not a second way to edit the document (edits go through tools
// and operations, so that they are undoable).
#pragma once

#include <QWidget>

class QPlainTextEdit;

namespace reconsim::gui {

class Workspace;

class LuaConsole : public QWidget {
  Q_OBJECT

 public:
  explicit LuaConsole(Workspace* workspace, QWidget* parent = nullptr);

  // Runs `code` and returns what it printed (and its error, if any).
  QString run(const QString& code);

 private:
  Workspace* workspace_;
  QPlainTextEdit* output_;
  QPlainTextEdit* input_;
};

}  // namespace reconsim::gui
