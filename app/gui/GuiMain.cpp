#include "gui/GuiMain.h"

#include <QVTKOpenGLNativeWidget.h>
#include <unistd.h>
#include <vtkOpenGLRenderWindow.h>

#include <CLI/CLI.hpp>
#include <QElapsedTimer>
#include <QFile>
#include <QScreen>
#include <QSurfaceFormat>
#include <QTimer>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <sstream>

#include "common/ResourcePaths.h"
#include "common/PluginRegistry.h"
#include "gui/logic/ProblemLog.h"
#include "gui/logic/Workspace.h"
#include "gui/widgets/MainWindow.h"

namespace reconsim::gui {

namespace {

// Seconds since this process started (from /proc, so that the dynamic loading of
// Qt and VTK before main() is counted too).
double secondsSinceProcessStart() {
  std::ifstream stat("/proc/self/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  const std::size_t close = text.rfind(')');
  if (close == std::string::npos) return -1;
  std::istringstream fields(text.substr(close + 2));
  std::string field;
  // Field 22 (starttime, in clock ticks since boot); fields after ')' start at 3.
  for (int i = 3; i <= 22 && (fields >> field); ++i) {
  }
  const double start = std::stod(field) / static_cast<double>(sysconf(_SC_CLK_TCK));
  timespec now{};
  clock_gettime(CLOCK_BOOTTIME, &now);
  return static_cast<double>(now.tv_sec) + now.tv_nsec * 1e-9 - start;
}

}  // namespace

HostApplication::HostApplication(int& argc, char** argv) : QApplication(argc, argv) {}

bool HostApplication::notify(QObject* receiver, QEvent* event) {
  bool handled = false;
  const QString who =
      receiver ? QString::fromLatin1(receiver->metaObject()->className()) : QStringLiteral("event");
  guarded(who, [&] { handled = QApplication::notify(receiver, event); });
  return handled;
}

void prepareApplication() {
  // No multisampling: Mesa's llvmpipe (Xvfb) shows a black view when VTK's
  // multisampled frame buffer is blitted into the widget's, and the tubes need none.
  vtkOpenGLRenderWindow::SetGlobalMaximumNumberOfMultiSamples(0);
  QSurfaceFormat format = QVTKOpenGLNativeWidget::defaultFormat();
  format.setSamples(0);
  QSurfaceFormat::setDefaultFormat(format);
  QCoreApplication::setOrganizationName(QStringLiteral("ReconSim"));
  QCoreApplication::setApplicationName(QStringLiteral("ReconSim"));
  QCoreApplication::setApplicationVersion(QStringLiteral(RECONSIM_VERSION));
}

int runGui(int argc, char** argv) {
  CLI::App app{"ReconSim: the graphical host (also `reconsim gui`)", "reconsim gui"};
  std::vector<std::string> models, pluginPaths;
  std::string muscles, recoveryDir, recovery = "ask", screenshot;
  int autosave = 0;
  bool benchmark = false;
  app.add_option("models", models,
                 "Models to open (.jnt files or folders); the shipped model if none");
  app.add_option("--muscles", muscles, "The muscle file of a single model given as a .jnt");
  app.add_option("--plugin-path", pluginPaths, "A folder of tool plugins, searched first")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_option("--recovery-dir", recoveryDir,
                 "Where autosaves go (default $RECONSIM_RECOVERY_DIR or the user's data folder)");
  app.add_option("--autosave-seconds", autosave,
                 "Autosave interval (default $RECONSIM_AUTOSAVE_SECONDS or 180)");
  app.add_option("--recovery", recovery, "What to do with what a crash left: ask, restore, discard")
      ->check(CLI::IsMember({"ask", "restore", "discard"}));
  app.add_flag("--benchmark-startup", benchmark,
               "Print the seconds from process start to the first rendered frame, then quit");
  app.add_option("--screenshot", screenshot,
                 "Save the main window to this PNG once drawn, then quit");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return app.exit(error);
  }

  if (qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY") &&
      qEnvironmentVariable("QT_QPA_PLATFORM") != QLatin1String("offscreen")) {
    std::cerr << "reconsim: no display to open the main window on (DISPLAY is not set).\n"
                 "Run it in a graphical session, or under xvfb-run, or use a command "
                 "(reconsim --help lists them, e.g. reconsim info).\n";
    return 1;
  }

  GuiOptions options;
  for (const auto& m : models) options.models += QString::fromStdString(m);
  options.muscleFile = QString::fromStdString(muscles);
  for (const auto& p : pluginPaths) options.pluginPaths += QString::fromStdString(p);
  options.recoveryFolder = QString::fromStdString(recoveryDir);
  options.autosaveSeconds = autosave;
  options.recovery = recovery == "restore"   ? RecoveryPolicy::Restore
                     : recovery == "discard" ? RecoveryPolicy::Discard
                                             : RecoveryPolicy::Ask;
  options.benchmarkStartup = benchmark;
  options.screenshot = QString::fromStdString(screenshot);

  prepareApplication();
  HostApplication application(argc, argv);

  PluginRegistry plugins;
  plugins.discover(pluginSearchPath(options.pluginPaths));
  for (const QString& line : plugins.summary()) {
    if (line.contains(QLatin1String(": refused: ")))
      std::cerr << "reconsim: plugin " << line.toStdString() << "\n";
  }

  MainWindow window(options, plugins);
  const bool quitAfterFrame = options.benchmarkStartup || !options.screenshot.isEmpty();
  window.setInteractive(!quitAfterFrame);
  QObject::connect(&window, &MainWindow::firstFrame, &window, [&] {
    if (options.benchmarkStartup) {
      std::printf("first frame after %.3f s\n", secondsSinceProcessStart());
      std::fflush(stdout);
    }
    if (!options.screenshot.isEmpty()) {
      // One more turn of the event loop so every dock has painted.
      QTimer::singleShot(300, &window, [&] {
        window.grab().save(options.screenshot);
        window.setInteractive(false);
        application.quit();
      });
    } else if (quitAfterFrame) {
      QTimer::singleShot(0, &application, &QApplication::quit);
    }
  });

  if (options.models.isEmpty() && options.openDefaultModel) {
    options.models += QString::fromStdString(default_model_path());
  }
  for (const QString& m : options.models) {
    if (!window.openModel(m, options.models.size() == 1 ? options.muscleFile : QString()) &&
        quitAfterFrame) {
      std::cerr << window.lastError().toStdString() << "\n";
    }
  }
  window.showAsAtStart();
  if (!quitAfterFrame) {
    QTimer::singleShot(0, &window, [&] { window.offerRecovery(options.recovery); });
  }
  const int status = application.exec();
  if (quitAfterFrame) {
    // Leave no autosave behind and skip the questions of a normal close.
    for (const auto& d : window.workspace()->documents()) window.recovery().discard(*d);
  }
  return status;
}

}  // namespace reconsim::gui
