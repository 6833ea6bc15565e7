// main() for the GUI test programs: a private Xvfb when DISPLAY is unset (so ctest
// needs no xvfb-run), settings and autosaves in a temporary folder, the surface
// format the VTK widget needs, then QTest. Arguments are QTest's, so ctest runs
// one test function per process: `test_gui_host kneeSliderMovesKnee`.
#pragma once

#include <QDir>
#include <QImage>
#include <QTemporaryDir>
#include <QtTest>
#include <cstdlib>
#include <iostream>
#include <memory>

#include "gui/GuiMain.h"
#include "reconsim/render/PrivateDisplay.h"

namespace reconsim::gui::testing {

// Scratch space for the whole process (settings, recovery folder, model copies).
inline QTemporaryDir& scratch() {
  static QTemporaryDir dir;
  return dir;
}

// The README's pictures (docs/images/NAME) as the tests make them: in
// $RECONSIM_DOCS_IMAGES when set (an absolute path, e.g. "$PWD/docs/images" to
// refresh the README's), otherwise in the build tree's docs-images folder, so
// that every run makes them afresh and they can be looked at.
inline bool saveDocsImage(const QImage& image, const QString& name) {
  const QByteArray env = qgetenv("RECONSIM_DOCS_IMAGES");
  const QString folder =
      env.isEmpty() ? QStringLiteral(RECONSIM_DOCS_IMAGES_DIR) : QString::fromLocal8Bit(env);
  if (!QDir().mkpath(folder)) return false;
  return !image.isNull() && image.save(folder + QLatin1Char('/') + name, "PNG");
}

// The tools come from the build's plugin folder (the test programs do not sit
// where the host looks, <executable>/../lib/reconsim/plugins), whatever the user set.
inline void useBuildPlugins() {
  setenv("RECONSIM_PLUGIN_PATH", RECONSIM_BUILD_PLUGIN_DIR, 1);
}

inline int runTests(QObject& tests, int argc, char** argv) {
  useBuildPlugins();
  std::unique_ptr<render::PrivateDisplay> display;
  if (!render::PrivateDisplay::display_available()) {
    try {
      display = std::make_unique<render::PrivateDisplay>();
    } catch (const std::exception& error) {
      std::cerr << "cannot start Xvfb: " << error.what() << "\n";
      return 1;
    }
  }
  const QByteArray root = scratch().path().toLocal8Bit();
  setenv("XDG_CONFIG_HOME", (root + "/config").constData(), 1);
  setenv("XDG_DATA_HOME", (root + "/data").constData(), 1);
  setenv("XDG_RUNTIME_DIR", root.constData(), 1);
  if (!getenv("RECONSIM_RECOVERY_DIR"))
    setenv("RECONSIM_RECOVERY_DIR", (root + "/recovery").constData(), 1);
  prepareApplication();
  HostApplication app(argc, argv);
  return QTest::qExec(&tests, argc, argv);
}

}  // namespace reconsim::gui::testing
