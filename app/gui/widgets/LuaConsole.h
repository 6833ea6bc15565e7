// Scripts > Lua console: Lua chunks run on the current document in the same
// sandbox as `reconsim run`, with what they print shown above the input. The
// document is rs.document() (require("reconsim").document()): a chunk's edits to
// it become one undo step of the document (DocumentScript.h). Each chunk runs in
// a fresh Lua state. Scripts > Run shows its output here too.
#pragma once

#include <QTemporaryDir>
#include <QWidget>

class QPlainTextEdit;

namespace reconsim::gui {

class Workspace;

class LuaConsole : public QWidget {
  Q_OBJECT

 public:
  explicit LuaConsole(Workspace* workspace, QWidget* parent = nullptr);

  // Runs `code` on the current document and returns what it printed (and its
  // error, if any).
  QString run(const QString& code);
  // Adds lines to the output (what a script run from the menu printed).
  void appendOutput(const QString& text);
  QString output() const;

 private:
  Workspace* workspace_;
  QPlainTextEdit* output_;
  QPlainTextEdit* input_;
  QTemporaryDir files_;  // the chunks' output folder, for the console's life
};

}  // namespace reconsim::gui
