// The host checks a plugin's API version both ways before loading any of its code:
// another major version is refused, and so is a newer minor one (it may call what
// this host does not have), while an older minor one loads. The checks are tried
// on metadata written here, and on real plugins built for a newer and an older
// minor version (tests/sdk/CMakeLists.txt).
#include <gtest/gtest.h>

#include <QJsonObject>
#include <QString>

#include "common/PluginRegistry.h"
#include "reconsim/sdk/SdkVersion.h"
#include "reconsim/sdk/ToolPlugin.h"

namespace reconsim::gui {
namespace {

QString version(int major, int minor) {
  return QStringLiteral("%1.%2").arg(major).arg(minor);
}

QJsonObject metadata(const QString& apiVersion, const QString& id = QStringLiteral("tool"),
                     const QString& iid = QStringLiteral(RECONSIM_TOOL_PLUGIN_IID)) {
  QJsonObject data;
  data[QStringLiteral("id")] = id;
  data[QStringLiteral("name")] = QStringLiteral("A tool");
  data[QStringLiteral("version")] = QStringLiteral("2.3.4");
  data[QStringLiteral("api_version")] = apiVersion;
  data[QStringLiteral("description")] = QStringLiteral("What it does.");
  QJsonObject meta;
  meta[QStringLiteral("IID")] = iid;
  meta[QStringLiteral("MetaData")] = data;
  return meta;
}

const QString kHost = QLatin1String(sdk::kApiVersion);

TEST(PluginApiVersion, TheHostsOwnVersionIsAccepted) {
  EXPECT_EQ(kHost, version(sdk::kApiMajor, sdk::kApiMinor));
  EXPECT_EQ(apiVersionRefusal(kHost), QString());
}

TEST(PluginApiVersion, AnOlderMinorVersionIsAccepted) {
  if (sdk::kApiMinor == 0)
    GTEST_SKIP() << "the host's API " << sdk::kApiVersion << " has no older minor";
  EXPECT_EQ(apiVersionRefusal(version(sdk::kApiMajor, sdk::kApiMinor - 1)), QString());
  EXPECT_EQ(apiVersionRefusal(version(sdk::kApiMajor, 0)), QString());
}

TEST(PluginApiVersion, ANewerMinorVersionIsRefusedWithItsReason) {
  const QString newer = version(sdk::kApiMajor, sdk::kApiMinor + 1);
  const QString reason = apiVersionRefusal(newer);
  EXPECT_EQ(reason, QStringLiteral("built for tool API %1, newer than this host's API %2: it may "
                                   "use what this host does not have (update ReconSim, or use a "
                                   "build of the plugin for API %2)")
                        .arg(newer, kHost));
  EXPECT_FALSE(apiVersionRefusal(version(sdk::kApiMajor, sdk::kApiMinor + 10)).isEmpty());
}

TEST(PluginApiVersion, AnotherMajorVersionIsRefusedEitherWay) {
  for (const QString& other : {version(sdk::kApiMajor + 1, 0), version(sdk::kApiMajor - 1, 9),
                               version(sdk::kApiMajor + 1, sdk::kApiMinor)}) {
    const QString reason = apiVersionRefusal(other);
    EXPECT_TRUE(reason.startsWith(QStringLiteral("built for tool API %1, this host has API %2: "
                                                 "another major version")
                                      .arg(other, kHost)))
        << reason.toStdString();
  }
}

TEST(PluginApiVersion, AVersionThatIsNotMajorDotMinorIsRefused) {
  for (const char* bad : {"", "1", "1.", ".1", "1.1.0", "one.two", "1.-1", " 1.1", "v1.1"}) {
    const QString reason = apiVersionRefusal(QLatin1String(bad));
    EXPECT_TRUE(reason.startsWith(QStringLiteral("the metadata has no valid \"api_version\"")))
        << "\"" << bad << "\": " << reason.toStdString();
    EXPECT_TRUE(reason.contains(kHost)) << reason.toStdString();
  }
}

TEST(PluginMetadata, GoodMetadataPassesAndFillsTheRecord) {
  PluginRegistry registry;
  PluginRecord record;
  EXPECT_EQ(registry.refusalForMetadata(metadata(kHost), record), QString());
  EXPECT_EQ(record.id, QStringLiteral("tool"));
  EXPECT_EQ(record.name, QStringLiteral("A tool"));
  EXPECT_EQ(record.version, QStringLiteral("2.3.4"));
  EXPECT_EQ(record.apiVersion, kHost);
  EXPECT_EQ(record.description, QStringLiteral("What it does."));
}

TEST(PluginMetadata, EachCheckRefusesWithItsOwnReason) {
  PluginRegistry registry;
  PluginRecord record;
  const QString newer = version(sdk::kApiMajor, sdk::kApiMinor + 1);
  EXPECT_TRUE(
      registry.refusalForMetadata(metadata(newer), record).contains(QStringLiteral("newer")));
  EXPECT_EQ(record.apiVersion, newer);  // the record says what the plugin declared
  EXPECT_TRUE(registry.refusalForMetadata(metadata(QString()), record)
                  .startsWith(QStringLiteral("the metadata has no valid \"api_version\"")));
  EXPECT_EQ(
      registry.refusalForMetadata(
          metadata(kHost, QStringLiteral("tool"), QStringLiteral("org.other.Plugin/1.0")), record),
      QStringLiteral("interface org.other.Plugin/1.0 is not " RECONSIM_TOOL_PLUGIN_IID));
  EXPECT_EQ(registry.refusalForMetadata(metadata(kHost, QString()), record),
            QStringLiteral("the metadata has no \"id\""));
  // Metadata with no object at all (what an empty QPluginLoader::metaData() gives).
  EXPECT_FALSE(registry.refusalForMetadata(QJsonObject(), record).isEmpty());
}

TEST(PluginRegistryFiles, APluginBuiltForANewerMinorVersionIsRefusedBeforeItLoads) {
  PluginRegistry registry;
  registry.examine(QStringLiteral(RECONSIM_NEWER_MINOR_PLUGIN));
  ASSERT_EQ(registry.plugins().size(), 1u);
  const PluginRecord& record = registry.plugins().front();
  EXPECT_FALSE(record.loaded);
  EXPECT_EQ(record.id, QStringLiteral("newer_minor"));
  EXPECT_EQ(record.reason, apiVersionRefusal(record.apiVersion));
  EXPECT_TRUE(record.reason.contains(QStringLiteral("newer than this host's API")))
      << record.reason.toStdString();
  EXPECT_EQ(registry.loadedCount(), 0);
}

TEST(PluginRegistryFiles, APluginBuiltForAnOlderMinorVersionLoads) {
#ifdef RECONSIM_OLDER_MINOR_PLUGIN
  PluginRegistry registry;
  registry.examine(QStringLiteral(RECONSIM_OLDER_MINOR_PLUGIN));
  ASSERT_EQ(registry.plugins().size(), 1u);
  const PluginRecord& record = registry.plugins().front();
  EXPECT_TRUE(record.loaded) << record.reason.toStdString();
  EXPECT_EQ(record.apiVersion, version(sdk::kApiMajor, sdk::kApiMinor - 1));
  EXPECT_NE(record.tool, nullptr);
  EXPECT_EQ(registry.find(QStringLiteral("older_minor")), &record);
#else
  GTEST_SKIP() << "the host's API " << sdk::kApiVersion << " has no older minor";
#endif
}

}  // namespace
}  // namespace reconsim::gui
