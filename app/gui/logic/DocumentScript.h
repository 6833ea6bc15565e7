// A Lua script run from the GUI (Scripts > Run, the Lua console) on the open
// document: the script gets the document's model as rs.document(), and what it
// does to it becomes one undo step of the document, in its procedure log and seen
// by every tool. rs.load_default() gives an independent copy of the document (as
// it was before the run) and rs.load() any model: edits to those stay in the
// script. What the script prints goes to `print` line by line, not to stdout.
#pragma once

#include <QString>
#include <functional>

namespace reconsim::gui {

class DocumentSession;

struct DocumentScriptRun {
  bool ok = false;
  QString error;       // the script's error, or why its edits did not apply
  QString printed;     // what it printed (print and io.write), as it wrote it
  int operations = 0;  // applied to the document
};

using PrintLine = std::function<void(const QString& line)>;

// `outputFolder`: where the script writes (its --out). The script's edits are
// applied only when it ran to its end; after an error the document is unchanged.
DocumentScriptRun runScriptFileOnDocument(DocumentSession& document, const QString& scriptFile,
                                          const QString& outputFolder,
                                          const PrintLine& print = {});
DocumentScriptRun runScriptCodeOnDocument(DocumentSession& document, const QString& code,
                                          const QString& outputFolder, double timeoutSeconds,
                                          const PrintLine& print = {});

}  // namespace reconsim::gui
