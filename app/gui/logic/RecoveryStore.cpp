#include "gui/logic/RecoveryStore.h"

#include <signal.h>
#include <unistd.h>

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStandardPaths>
#include <algorithm>
#include <cerrno>

#include "gui/logic/DocumentSession.h"
#include "reconsim/io/ModelWriter.h"

namespace reconsim::gui {

namespace {

bool processRunning(qint64 pid) {
  if (pid <= 0) return false;
  if (pid == QCoreApplication::applicationPid()) return true;
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

}  // namespace

QString RecoveryStore::defaultFolder() {
  const QString env = qEnvironmentVariable("RECONSIM_RECOVERY_DIR");
  if (!env.isEmpty()) return env;
  return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) +
         QStringLiteral("/recovery");
}

int RecoveryStore::defaultIntervalSeconds() {
  bool ok = false;
  const int seconds = qEnvironmentVariableIntValue("RECONSIM_AUTOSAVE_SECONDS", &ok);
  return ok && seconds > 0 ? seconds : 180;
}

RecoveryStore::RecoveryStore(QString folder) : folder_(std::move(folder)) {}

QString RecoveryStore::documentFolder(const DocumentSession& document) const {
  return folder_ +
         QStringLiteral("/%1-%2").arg(QCoreApplication::applicationPid()).arg(document.serial());
}

void RecoveryStore::autosave(const DocumentSession& document) {
  const QString dir = documentFolder(document);
  QDir().mkpath(dir);
  save_model(document.model(), dir.toStdString(), "model", true);
  write_file_atomically((dir + QStringLiteral("/procedure.lua")).toStdString(),
                        document.procedure().toStdString());
  QJsonObject info;
  info[QStringLiteral("name")] = document.modelName();
  info[QStringLiteral("joint_file")] = document.jointFile();
  info[QStringLiteral("muscle_file")] = document.muscleFile();
  info[QStringLiteral("pid")] = QCoreApplication::applicationPid();
  info[QStringLiteral("saved_at")] = QDateTime::currentDateTimeUtc().toString(Qt::ISODate);
  // info.json last: a folder without it is an autosave that did not finish.
  write_file_atomically((dir + QStringLiteral("/info.json")).toStdString(),
                        QJsonDocument(info).toJson().toStdString());
}

void RecoveryStore::discard(const DocumentSession& document) {
  QDir(documentFolder(document)).removeRecursively();
}

std::vector<RecoveryEntry> RecoveryStore::pending() const {
  std::vector<RecoveryEntry> entries;
  const QDir root(folder_);
  for (const QFileInfo& sub : root.entryInfoList(QDir::Dirs | QDir::NoDotAndDotDot, QDir::Time)) {
    QFile file(sub.absoluteFilePath() + QStringLiteral("/info.json"));
    if (!file.open(QIODevice::ReadOnly)) continue;
    const QJsonObject info = QJsonDocument::fromJson(file.readAll()).object();
    if (processRunning(info.value(QStringLiteral("pid")).toVariant().toLongLong())) continue;
    RecoveryEntry e;
    e.folder = sub.absoluteFilePath();
    e.name = info.value(QStringLiteral("name")).toString();
    e.jointFile = info.value(QStringLiteral("joint_file")).toString();
    e.muscleFile = info.value(QStringLiteral("muscle_file")).toString();
    e.savedAt = info.value(QStringLiteral("saved_at")).toString();
    entries.push_back(e);
  }
  std::reverse(entries.begin(), entries.end());
  return entries;
}

std::unique_ptr<DocumentSession> RecoveryStore::restore(const RecoveryEntry& entry,
                                                        const SegmentBoneCutter& boneCutter) {
  auto document = DocumentSession::open(entry.folder + QStringLiteral("/model.jnt"), QString(),
                                        boneCutter);
  document->setFiles(entry.jointFile, entry.muscleFile);
  document->setModified(true);
  remove(entry);
  return document;
}

void RecoveryStore::remove(const RecoveryEntry& entry) {
  QDir(entry.folder).removeRecursively();
}

}  // namespace reconsim::gui
