#include "common/PluginRegistry.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QLibrary>
#include <QPluginLoader>
#include <QRegularExpression>
#include <exception>

#include "reconsim/sdk/SdkVersion.h"
#include "reconsim/sdk/ToolPlugin.h"

#ifndef RECONSIM_INSTALLED_PLUGIN_DIR
#define RECONSIM_INSTALLED_PLUGIN_DIR ""
#endif

namespace reconsim::gui {

namespace {

QString executableFolder() {
  // /proc/self/exe rather than QCoreApplication::applicationDirPath(): the CLI
  // asks before (or without) creating an application object.
  const QFileInfo exe(QStringLiteral("/proc/self/exe"));
  return QFileInfo(exe.symLinkTarget()).absolutePath();
}

}  // namespace

QJsonObject PluginRecord::toJson() const {
  QJsonObject o;
  o[QStringLiteral("file")] = file;
  o[QStringLiteral("id")] = id;
  o[QStringLiteral("name")] = name;
  o[QStringLiteral("version")] = version;
  o[QStringLiteral("api_version")] = apiVersion;
  o[QStringLiteral("description")] = description;
  o[QStringLiteral("status")] = loaded ? QStringLiteral("loaded") : QStringLiteral("refused");
  if (!loaded) o[QStringLiteral("reason")] = reason;
  return o;
}

QStringList pluginSearchPath(const QStringList& extra) {
  QStringList candidates = extra;
  const QString env = qEnvironmentVariable("RECONSIM_PLUGIN_PATH");
  candidates += env.split(QLatin1Char(':'), Qt::SkipEmptyParts);
  candidates += executableFolder() + QStringLiteral("/../lib/reconsim/plugins");
  candidates += QStringLiteral(RECONSIM_INSTALLED_PLUGIN_DIR);
  QStringList folders;
  for (const QString& c : candidates) {
    if (c.isEmpty()) continue;
    const QFileInfo info(c);
    if (!info.isDir()) continue;
    const QString canonical = info.canonicalFilePath();
    if (!folders.contains(canonical)) folders += canonical;
  }
  return folders;
}

QString apiVersionRefusal(const QString& apiVersion) {
  const QString host = QLatin1String(sdk::kApiVersion);
  static const QRegularExpression majorMinor(QStringLiteral("^(\\d+)\\.(\\d+)$"));
  const QRegularExpressionMatch match = majorMinor.match(apiVersion);
  if (!match.hasMatch()) {
    return QStringLiteral(
               "the metadata has no valid \"api_version\" (\"MAJOR.MINOR\"; this host has API %1)")
        .arg(host);
  }
  const int major = match.captured(1).toInt();
  const int minor = match.captured(2).toInt();
  if (major != sdk::kApiMajor) {
    return QStringLiteral(
               "built for tool API %1, this host has API %2: another major version "
               "(rebuild the plugin against this SDK)")
        .arg(apiVersion, host);
  }
  if (minor > sdk::kApiMinor) {
    return QStringLiteral(
               "built for tool API %1, newer than this host's API %2: it may use what "
               "this host does not have (update ReconSim, or use a build of the "
               "plugin for API %2)")
        .arg(apiVersion, host);
  }
  return QString();
}

PluginRegistry::~PluginRegistry() {
  // Plugin instances are owned by their loaders' libraries; unloading here would
  // pull code from under widgets the host may still be destroying, so the
  // libraries stay loaded until the process ends.
  for (QPluginLoader* loader : loaders_) delete loader;
}

void PluginRegistry::discover(const QStringList& folders) {
  for (const QString& folder : folders) {
    const QDir dir(folder);
    const QFileInfoList files = dir.entryInfoList(QDir::Files | QDir::NoDotAndDotDot, QDir::Name);
    for (const QFileInfo& file : files) {
      if (!QLibrary::isLibrary(file.fileName())) continue;
      examine(file.absoluteFilePath());
    }
  }
}

void PluginRegistry::examine(const QString& file) {
  PluginRecord record;
  record.file = QFileInfo(file).absoluteFilePath();
  record.name = QFileInfo(file).fileName();
  auto refuse = [&](const QString& reason) {
    record.reason = reason;
    records_.push_back(record);
  };

  auto* loader = new QPluginLoader(record.file);
  const QJsonObject meta = loader->metaData();
  if (meta.isEmpty()) {
    // QPluginLoader found no plugin metadata: not a Qt plugin, or a damaged file.
    QString why = loader->errorString();
    if (why.isEmpty() || why == QLatin1String("Unknown error")) {
      why = QStringLiteral("not a Qt plugin or a damaged library (no plugin metadata)");
    }
    delete loader;
    return refuse(QStringLiteral("cannot read the plugin metadata: ") + why);
  }
  const QString refusal = refusalForMetadata(meta, record);
  if (!refusal.isEmpty()) {
    delete loader;
    return refuse(refusal);
  }
  QObject* instance = nullptr;
  try {
    // instance() runs the plugin's static constructors and its QObject's.
    instance = loader->instance();
  } catch (const std::exception& error) {
    delete loader;
    return refuse(QStringLiteral("the plugin threw while loading: ") +
                  QString::fromUtf8(error.what()));
  } catch (...) {
    delete loader;
    return refuse(QStringLiteral("the plugin threw while loading"));
  }
  if (!instance) {
    const QString why = loader->errorString();
    delete loader;
    return refuse(QStringLiteral("cannot load the library: ") + why);
  }
  auto* tool = qobject_cast<sdk::ToolPlugin*>(instance);
  if (!tool) {
    loader->unload();
    delete loader;
    return refuse(QStringLiteral("the plugin object does not implement %1")
                      .arg(QLatin1String(RECONSIM_TOOL_PLUGIN_IID)));
  }
  record.loaded = true;
  record.tool = tool;
  record.instance = instance;
  loaders_.push_back(loader);
  records_.push_back(record);
}

QString PluginRegistry::refusalForMetadata(const QJsonObject& metaData,
                                           PluginRecord& record) const {
  const QString iid = metaData.value(QStringLiteral("IID")).toString();
  const QJsonObject data = metaData.value(QStringLiteral("MetaData")).toObject();
  record.id = data.value(QStringLiteral("id")).toString();
  if (!data.value(QStringLiteral("name")).toString().isEmpty()) {
    record.name = data.value(QStringLiteral("name")).toString();
  }
  record.version = data.value(QStringLiteral("version")).toString();
  record.apiVersion = data.value(QStringLiteral("api_version")).toString();
  record.description = data.value(QStringLiteral("description")).toString();

  // The version first: a plugin of another major version has another IID too,
  // and its version says more to the user than the IID does.
  const QString versionRefusal = apiVersionRefusal(record.apiVersion);
  if (!versionRefusal.isEmpty()) return versionRefusal;
  if (iid != QLatin1String(RECONSIM_TOOL_PLUGIN_IID)) {
    return QStringLiteral("interface %1 is not %2")
        .arg(iid, QLatin1String(RECONSIM_TOOL_PLUGIN_IID));
  }
  if (record.id.isEmpty()) return QStringLiteral("the metadata has no \"id\"");
  if (const PluginRecord* other = find(record.id)) {
    return QStringLiteral("a plugin with id \"%1\" is already loaded from %2")
        .arg(record.id, other->file);
  }
  return QString();
}

const PluginRecord* PluginRegistry::find(const QString& id) const {
  for (const PluginRecord& r : records_) {
    if (r.loaded && r.id == id) return &r;
  }
  return nullptr;
}

int PluginRegistry::loadedCount() const {
  int n = 0;
  for (const PluginRecord& r : records_) n += r.loaded ? 1 : 0;
  return n;
}

QStringList PluginRegistry::summary() const {
  QStringList lines;
  for (const PluginRecord& r : records_) {
    QString line = QStringLiteral("%1 (%2): ").arg(r.name, r.file);
    line += r.loaded ? QStringLiteral("loaded") : QStringLiteral("refused: ") + r.reason;
    lines += line;
  }
  return lines;
}

}  // namespace reconsim::gui
