#include "gui/logic/ProblemLog.h"

#include <QDebug>

namespace reconsim::gui {

ProblemLog& ProblemLog::instance() {
  static ProblemLog log;
  return log;
}

void ProblemLog::report(const QString& source, const QString& message) {
  const QString line = source + QStringLiteral(": ") + message;
  entries_ += line;
  qWarning().noquote() << "reconsim:" << line;
  emit reported(line);
}

}  // namespace reconsim::gui
