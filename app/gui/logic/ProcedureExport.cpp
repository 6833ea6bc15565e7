#include "gui/logic/ProcedureExport.h"

#include <QFileInfo>

#include "common/ResourcePaths.h"
#include "gui/logic/DocumentSession.h"
#include "reconsim/io/ModelWriter.h"

namespace reconsim::gui {

namespace {
bool sameFile(const QString& a, const QString& b) {
  const QString ca = QFileInfo(a).canonicalFilePath();
  return !ca.isEmpty() && ca == QFileInfo(b).canonicalFilePath();
}
}  // namespace

ProcedureModelSource procedureSource(const DocumentSession& document) {
  ProcedureModelSource source;
  const QString joint = document.originJointFile();
  if (joint.isEmpty()) return source;
  // The shipped model is a folder (default_model_path()) with its joint and
  // muscle files.
  const QString shipped = QString::fromStdString(default_model_path());
  const QString muscle = document.originMuscleFile();
  if (sameFile(QFileInfo(joint).absolutePath(), shipped) &&
      (muscle.isEmpty() || sameFile(QFileInfo(muscle).absolutePath(), shipped))) {
    source.shipped_default = true;
    return source;
  }
  source.model_file = joint.toStdString();
  source.muscle_file = document.originMuscleFile().toStdString();
  return source;
}

void writeStandaloneProcedure(const DocumentSession& document, const QString& luaFile) {
  ProcedureModelSource source = procedureSource(document);
  if (!source.shipped_default && source.model_file.empty()) {
    const QFileInfo script(luaFile);
    const QString folder =
        script.absolutePath() + QLatin1Char('/') + script.completeBaseName() + QStringLiteral("_start");
    const SavedFiles saved =
        save_model(document.surgery().original(), folder.toStdString(), "model", true);
    source.model_file = saved.joint_file;
    source.muscle_file = saved.muscle_file;
  }
  write_file_atomically(luaFile.toStdString(),
                        standalone_procedure(document.surgery(), source));
}

}  // namespace reconsim::gui
