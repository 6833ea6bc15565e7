// Problems reported from the plugin boundary: exceptions that escaped a tool's
// slot or event handler, and what tools report through ModelSession. The host
// lists them in Help > Plugins and shows the last one in the status bar.
#pragma once

#include <QObject>
#include <QStringList>

namespace reconsim::gui {

class ProblemLog : public QObject {
  Q_OBJECT

 public:
  static ProblemLog& instance();

  void report(const QString& source, const QString& message);
  const QStringList& entries() const { return entries_; }

 signals:
  void reported(const QString& line);

 private:
  QStringList entries_;
};

// Runs `f`, and reports instead of letting an exception through: the boundary
// between the host and a plugin's code, where an escaping exception would
// otherwise unwind through Qt and end the program.
template <typename F>
bool guarded(const QString& source, F&& f) {
  try {
    f();
    return true;
  } catch (const std::exception& error) {
    ProblemLog::instance().report(source, QString::fromUtf8(error.what()));
  } catch (...) {
    ProblemLog::instance().report(source, QStringLiteral("unknown exception"));
  }
  return false;
}

}  // namespace reconsim::gui
