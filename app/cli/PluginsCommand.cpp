// reconsim plugins [--json] [--plugin-path DIR...]: the tool plugins the host
// would find, loaded or refused with the reason. Needs no display: the plugins
// are loaded (so a broken one shows here as it would in the host) but no tool
// window is made.
#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <iostream>

#include "cli/Commands.h"
#include "common/PluginRegistry.h"
#include "reconsim/sdk/SdkVersion.h"

namespace reconsim {

void add_plugins_command(CLI::App& app, int& status) {
  struct Options {
    bool json = false;
    std::vector<std::string> paths;
  };
  auto options = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("plugins", "List the tool plugins found and why any was refused");
  cmd->add_flag("--json", options->json, "Print JSON instead of text");
  cmd->add_option("--plugin-path", options->paths, "A folder of tool plugins, searched first")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd->callback([options, &status] {
    int argc = 1;
    char name[] = "reconsim";
    char* argv[] = {name, nullptr};
    QCoreApplication application(argc, argv);
    QStringList extra;
    for (const auto& p : options->paths) extra += QString::fromStdString(p);
    const QStringList folders = gui::pluginSearchPath(extra);
    gui::PluginRegistry registry;
    registry.discover(folders);
    if (options->json) {
      QJsonArray plugins;
      for (const auto& r : registry.plugins()) plugins.append(r.toJson());
      QJsonObject root;
      root[QStringLiteral("api_version")] = QLatin1String(sdk::kApiVersion);
      root[QStringLiteral("search_path")] = QJsonArray::fromStringList(folders);
      root[QStringLiteral("plugins")] = plugins;
      std::cout << QJsonDocument(root).toJson(QJsonDocument::Indented).toStdString();
    } else {
      std::cout << "tool API " << sdk::kApiVersion
                << "; searched: " << folders.join(QStringLiteral(", ")).toStdString() << "\n";
      for (const QString& line : registry.summary()) std::cout << line.toStdString() << "\n";
      if (registry.plugins().empty()) std::cout << "no plugins found\n";
    }
    status = 0;
  });
}

}  // namespace reconsim
