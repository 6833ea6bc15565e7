#include "gui/logic/ProcedureExport.h"

#include <QFileInfo>

#include "cli/ResourcePaths.h"
#include "gui/logic/DocumentSession.h"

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

QString standaloneProcedure(const DocumentSession& document) {
  return QString::fromStdString(standalone_procedure(document.surgery(), procedureSource(document)));
}

}  // namespace reconsim::gui
