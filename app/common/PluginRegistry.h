// Finding and loading tool plugins (no widgets, so `reconsim plugins` and the
// tests use it without a display).
//
// Every file in the search folders that looks like a library is examined: its
// metadata is read (QPluginLoader::metaData, which does not run the library's
// code) and checked for our IID and API version before the library is loaded. A plugin that fails
// any step is recorded with the reason and skipped; nothing a plugin does at this stage stops the
// host.
#pragma once

#include <QJsonObject>
#include <QString>
#include <QStringList>
#include <vector>

class QPluginLoader;

namespace reconsim::sdk {
class ToolPlugin;
}

namespace reconsim::gui {

struct PluginRecord {
  QString file;  // absolute path
  QString id;    // from the metadata; empty when it could not be read
  QString name;
  QString version;
  QString apiVersion;
  QString description;
  bool loaded = false;
  QString reason;                             // why it was refused; empty when loaded
  reconsim::sdk::ToolPlugin* tool = nullptr;  // when loaded
  QObject* instance = nullptr;

  QJsonObject toJson() const;
};

// The folders searched, in order: `extra` (--plugin-path), $RECONSIM_PLUGIN_PATH
// (colon-separated), <executable>/../lib/reconsim/plugins (the build tree and an
// installation both have it), and the installed plugin folder. Duplicates and
// missing folders are dropped.
QStringList pluginSearchPath(const QStringList& extra);

// Why a plugin built for tool API `apiVersion` ("MAJOR.MINOR", from its metadata)
// cannot run on this host (sdk::kApiVersion); empty when it can. It can when the
// major numbers agree and its minor number is not above the host's: a minor
// version only adds, so an older plugin finds everything it uses, while a newer
// one may call what this host does not have.
QString apiVersionRefusal(const QString& apiVersion);

class PluginRegistry {
 public:
  PluginRegistry() = default;
  ~PluginRegistry();
  PluginRegistry(const PluginRegistry&) = delete;
  PluginRegistry& operator=(const PluginRegistry&) = delete;

  // Examines every library in `folders` (see above) and loads those that pass.
  // A second plugin with an id already loaded is refused.
  void discover(const QStringList& folders);
  // Examines one file (also used for files given directly).
  void examine(const QString& file);

  // The checks made on a plugin's metadata (the object QPluginLoader::metaData()
  // gives: "IID" and "MetaData") before any of its code is loaded: the API
  // version, the IID, and an id that is set and not taken by a loaded plugin.
  // Copies the metadata's fields into `record`; returns why the plugin is refused,
  // or an empty string when it may be loaded.
  QString refusalForMetadata(const QJsonObject& metaData, PluginRecord& record) const;

  const std::vector<PluginRecord>& plugins() const { return records_; }
  const PluginRecord* find(const QString& id) const;
  int loadedCount() const;

  // A line per plugin: "name (file): loaded" or "name (file): refused: reason".
  QStringList summary() const;

 private:
  std::vector<PluginRecord> records_;
  std::vector<QPluginLoader*> loaders_;  // kept so that loaded plugins stay loaded
};

}  // namespace reconsim::gui
