#include "gui/logic/DocumentScript.h"

#include <QFileInfo>
#include <QTemporaryDir>

#include "gui/logic/DocumentSession.h"
#include "gui/logic/ProcedureExport.h"
#include "reconsim/io/ModelWriter.h"
#include "reconsim/render/lua/LuaRenderLibrary.h"
#include "reconsim/script/ScriptRunner.h"

namespace reconsim::gui {

namespace {

enum class Source { File, Code };

DocumentScriptRun run(DocumentSession& document, Source source, const QString& text,
                      const QString& outputFolder, double timeoutSeconds, const PrintLine& print) {
  DocumentScriptRun outcome;
  // rs.load_default(): the document as it is now, as files of its own, so that a
  // script that loads it gets an independent model.
  QTemporaryDir copy;
  ScriptOptions options;
  try {
    save_model(document.model(), copy.path().toStdString(), "model", true);
  } catch (const std::exception& error) {
    outcome.error = QString::fromUtf8(error.what());
    return outcome;
  }
  options.output_dir = outputFolder.toStdString();
  options.read_dirs = {document.modelFolder().toStdString(), copy.path().toStdString()};
  options.default_model = (copy.path() + QStringLiteral("/model.jnt")).toStdString();
  if (timeoutSeconds > 0) options.timeout_seconds = timeoutSeconds;
  options.document = &document.model();
  options.document_folder = document.modelFolder().toStdString();
  options.document_source = procedureSource(document);
  // The pictures of `reconsim run` in the host too: a script written there runs here.
  options.libraries.push_back(render::picture_lua_library());
  // The script's osteotomies cut bones as the document's own do.
  options.bone_cutter = document.surgery().bone_cutter();
  // print and io.write hand over text; the console is given whole lines.
  QString pending;
  options.print = [&](const std::string& text) {
    const QString t = QString::fromStdString(text);
    outcome.printed += t;
    pending += t;
    int end;
    while ((end = pending.indexOf(QLatin1Char('\n'))) >= 0) {
      if (print) print(pending.left(end));
      pending.remove(0, end + 1);
    }
  };
  const auto flush = [&] {
    if (!pending.isEmpty() && print) print(pending);
    pending.clear();
  };

  ScriptResult result;
  try {
    ScriptRunner runner(options);
    result = source == Source::File ? runner.run_file(text.toStdString())
                                    : runner.run_string(text.toStdString(), "console");
  } catch (const std::exception& error) {
    flush();
    outcome.error = QString::fromUtf8(error.what());
    return outcome;
  }
  flush();
  if (!result.ok) {
    outcome.error = QString::fromStdString(result.error);
    return outcome;
  }
  const QString name =
      source == Source::File ? QFileInfo(text).fileName() : QStringLiteral("console");
  const int count = static_cast<int>(result.document_operations.size());
  QString error;
  if (!document.applyScript(result.document_operations,
                            QStringLiteral("script %1 (%2 edit(s))").arg(name).arg(count),
                            &error)) {
    outcome.error = QStringLiteral("the script's edits do not apply to the document: %1").arg(error);
    return outcome;
  }
  outcome.ok = true;
  outcome.operations = count;
  return outcome;
}

}  // namespace

DocumentScriptRun runScriptFileOnDocument(DocumentSession& document, const QString& scriptFile,
                                          const QString& outputFolder, const PrintLine& print) {
  return run(document, Source::File, scriptFile, outputFolder, 0, print);
}

DocumentScriptRun runScriptCodeOnDocument(DocumentSession& document, const QString& code,
                                          const QString& outputFolder, double timeoutSeconds,
                                          const PrintLine& print) {
  return run(document, Source::Code, code, outputFolder, timeoutSeconds, print);
}

}  // namespace reconsim::gui
