// The main window's layout: the first start fills the screen
// with the model viewer in the middle and every other tool in one tabbed dock
// area; the layout the user leaves is there at the next start; Window > Reset
// layout brings the first start's back; a closed model is no longer drawn.
// The first start at 1600x1000 is the README's main-window picture.
#include <QAction>
#include <QDockWidget>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QScreen>
#include <QSet>
#include <algorithm>

#include "GuiTestMain.h"
#include "gui/logic/DocumentSession.h"
#include "common/PluginRegistry.h"
#include "gui/logic/Workspace.h"
#include "gui/widgets/MainWindow.h"

using namespace reconsim;
using namespace reconsim::gui;

namespace {

const QString kModel = QStringLiteral(RECONSIM_TEST_MODEL);

// The docks and where they are, one line each, sorted: area, floating, open (its
// Tools menu entry checked, whether or not its tab is in front) and the docks it
// shares a tab group with.
QStringList describeLayout(const QMainWindow& window) {
  QStringList lines;
  for (QDockWidget* dock : window.findChildren<QDockWidget*>()) {
    QStringList group;
    for (QDockWidget* other : window.tabifiedDockWidgets(dock)) group << other->objectName();
    group.sort();
    lines << QStringLiteral("%1 area=%2 floating=%3 open=%4 tabs=[%5]")
                 .arg(dock->objectName())
                 .arg(static_cast<int>(window.dockWidgetArea(dock)))
                 .arg(dock->isFloating())
                 .arg(dock->toggleViewAction()->isChecked())
                 .arg(group.join(','));
  }
  lines.sort();
  return lines;
}

int distinctColors(const QImage& image) {
  QSet<QRgb> colors;
  for (int y = 0; y < image.height(); y += 3) {
    for (int x = 0; x < image.width(); x += 3) colors.insert(image.pixel(x, y));
  }
  return colors.size();
}

}  // namespace

class LayoutTest : public QObject {
  Q_OBJECT

 private:
  PluginRegistry plugins_;
  int settingsCount_ = 0;

  // A settings file of its own: what the window sees is a first start.
  QString freshSettings() {
    return testing::scratch().path() + QStringLiteral("/settings-%1.ini").arg(++settingsCount_);
  }

  std::unique_ptr<MainWindow> start(const QString& settingsFile, bool withModel = true) {
    GuiOptions options;
    options.settingsFile = settingsFile;
    auto window = std::make_unique<MainWindow>(options, plugins_);
    window->setInteractive(false);
    if (withModel && !window->openModel(kModel)) {
      qWarning("%s", qPrintable(window->lastError()));
      return nullptr;
    }
    window->showAsAtStart();
    if (!QTest::qWaitForWindowExposed(window.get())) return nullptr;
    QTest::qWait(200);
    return window;
  }

  static QDockWidget* dock(const MainWindow& window, const QString& name) {
    return window.findChild<QDockWidget*>(name);
  }

  static QImage frame(QWidget* viewer) {
    QImage image;
    QMetaObject::invokeMethod(viewer, "grabFrame", Q_RETURN_ARG(QImage, image));
    return image;
  }

 private slots:
  void initTestCase() {
    plugins_.discover(pluginSearchPath({}));
    for (const char* id : {"viewer", "joint_editor", "muscle_editor", "plot_maker", "osteotomy",
                           "motion_player", "moment_table"}) {
      QVERIFY2(plugins_.find(QString::fromLatin1(id)), id);
    }
  }

  void firstStartFillsScreenAroundViewer() {
    const std::unique_ptr<MainWindow> window = start(freshSettings());
    QVERIFY(window);
    QVERIFY(!window->layoutRestored());
    // The window fills the screen.
    QCOMPARE(window->frameGeometry().size(), window->screen()->availableGeometry().size());

    // At 1600x1000, as the issue saw it: the viewer is the central widget and has
    // most of the window.
    window->resize(1600, 1000);
    QTest::qWait(300);
    QWidget* viewer = window->toolWidget(MainWindow::mainViewTool());
    QVERIFY(viewer);
    QCOMPARE(window->centralWidget(), viewer);
    const double windowArea = 1600.0 * 1000.0;
    const double viewerArea = double(viewer->width()) * viewer->height();
    QVERIFY2(viewerArea >= 0.5 * windowArea,
             qPrintable(QStringLiteral("viewer %1x%2").arg(viewer->width()).arg(viewer->height())));
    auto* view = viewer->findChild<QWidget*>(QStringLiteral("view"));
    QVERIFY(view);
    QVERIFY2(view->width() >= 800 && view->height() >= 500,
             qPrintable(QStringLiteral("3D view %1x%2").arg(view->width()).arg(view->height())));

    // The model browser and every tool share one tab group on the right, the
    // models' tab in front; the console and the undo history are closed.
    QDockWidget* models = dock(*window, QStringLiteral("dock.models"));
    QVERIFY(models);
    QVERIFY(models->isVisible() && !models->visibleRegion().isEmpty());
    QCOMPARE(window->dockWidgetArea(models), Qt::RightDockWidgetArea);
    const QList<QDockWidget*> group = window->tabifiedDockWidgets(models);
    QSet<QString> tabs;
    for (QDockWidget* d : group) tabs << d->objectName();
    for (const char* id : {"joint_editor", "muscle_editor", "plot_maker", "osteotomy",
                           "motion_player", "moment_table"}) {
      const QString name = QStringLiteral("tool.") + id;
      QVERIFY2(tabs.contains(name), qPrintable(name));
      QVERIFY2(!dock(*window, name)->isFloating(), qPrintable(name));
    }
    QVERIFY(!dock(*window, QStringLiteral("tool.viewer")));
    for (const char* name : {"dock.luaConsole", "dock.undoHistory"}) {
      QVERIFY2(!dock(*window, QString::fromLatin1(name))->toggleViewAction()->isChecked(), name);
    }
    // Every tool opens from the Tools menu, in front of its tab group.
    QDockWidget* plot = dock(*window, QStringLiteral("tool.plot_maker"));
    QAction* entry = plot->toggleViewAction();
    QMenu* tools = nullptr;
    for (QAction* menu : window->menuBar()->actions()) {
      if (menu->text() == QStringLiteral("&Tools")) tools = menu->menu();
    }
    QVERIFY(tools && tools->actions().contains(entry));
    entry->trigger();  // closes it
    QVERIFY(!entry->isChecked());
    entry->trigger();  // opens it again
    QTest::qWait(100);
    QVERIFY(plot->isVisible() && !plot->visibleRegion().isEmpty());
    QVERIFY(models->visibleRegion().isEmpty());  // its tab is behind now
    QVERIFY(window->tabifiedDockWidgets(models).contains(plot));
    models->raise();
    QTest::qWait(300);

    // The README's picture: this first start at 1600x1000.
    QVERIFY(testing::saveDocsImage(window->grab().toImage(), QStringLiteral("main-window.png")));
  }

  void savedLayoutIsRestored() {
    const QString settings = freshSettings();
    QStringList arranged;
    {
      const std::unique_ptr<MainWindow> window = start(settings);
      QVERIFY(window);
      // The user moves the plot maker to the left, closes the muscle editor and
      // makes the window smaller.
      QDockWidget* plot = dock(*window, QStringLiteral("tool.plot_maker"));
      window->removeDockWidget(plot);
      window->addDockWidget(Qt::LeftDockWidgetArea, plot);
      plot->show();
      dock(*window, QStringLiteral("tool.muscle_editor"))->close();
      window->showNormal();
      window->resize(1200, 800);
      QTest::qWait(200);
      arranged = describeLayout(*window);
      QVERIFY(window->close());  // saves the layout
    }
    const std::unique_ptr<MainWindow> window = start(settings);
    QVERIFY(window);
    QVERIFY(window->layoutRestored());
    QCOMPARE(window->size(), QSize(1200, 800));
    QCOMPARE(window->dockWidgetArea(dock(*window, QStringLiteral("tool.plot_maker"))),
             Qt::LeftDockWidgetArea);
    QVERIFY(!dock(*window, QStringLiteral("tool.muscle_editor"))->toggleViewAction()->isChecked());
    QCOMPARE(describeLayout(*window), arranged);
    // Recent files are in the same settings.
    QVERIFY(QSettings(settings, QSettings::IniFormat)
                .value(QStringLiteral("recentFiles"))
                .toStringList()
                .size() == 1);
  }

  void resetLayoutRestoresDefault() {
    QStringList defaults;
    {
      const std::unique_ptr<MainWindow> fresh = start(freshSettings());
      QVERIFY(fresh);
      defaults = describeLayout(*fresh);
    }
    const std::unique_ptr<MainWindow> window = start(freshSettings());
    QVERIFY(window);
    QCOMPARE(describeLayout(*window), defaults);
    // Scrambled: a tool floating, one on the left, one closed, the console open,
    // the window small.
    dock(*window, QStringLiteral("tool.joint_editor"))->setFloating(true);
    QDockWidget* plot = dock(*window, QStringLiteral("tool.plot_maker"));
    window->removeDockWidget(plot);
    window->addDockWidget(Qt::LeftDockWidgetArea, plot);
    plot->show();
    dock(*window, QStringLiteral("tool.osteotomy"))->close();
    dock(*window, QStringLiteral("dock.luaConsole"))->show();
    window->showNormal();
    window->resize(900, 600);
    QTest::qWait(200);
    QVERIFY(describeLayout(*window) != defaults);

    auto* reset = window->findChild<QAction*>(QStringLiteral("action.resetLayout"));
    QVERIFY(reset);
    reset->trigger();
    QTest::qWait(300);
    QCOMPARE(describeLayout(*window), defaults);
    QCOMPARE(window->frameGeometry().size(), window->screen()->availableGeometry().size());
    QWidget* viewer = window->toolWidget(MainWindow::mainViewTool());
    QCOMPARE(window->centralWidget(), viewer);
    QVERIFY(double(viewer->width()) * viewer->height() >= 0.5 * window->width() * window->height());
  }

  void closedModelIsNotDrawn() {
    const std::unique_ptr<MainWindow> window = start(freshSettings());
    QVERIFY(window);
    QWidget* viewer = window->toolWidget(MainWindow::mainViewTool());
    bool shows = false;
    QMetaObject::invokeMethod(viewer, "showsModel", Q_RETURN_ARG(bool, shows));
    QVERIFY(shows);
    QVERIFY(distinctColors(frame(viewer)) > 20);

    auto* close = window->findChild<QAction*>(QStringLiteral("action.closeModel"));
    QVERIFY(close);
    close->trigger();
    QCOMPARE(window->workspace()->count(), 0);
    QTest::qWait(200);
    QMetaObject::invokeMethod(viewer, "showsModel", Q_RETURN_ARG(bool, shows));
    QVERIFY(!shows);
    // The view is blank: one colour, nothing of the model left in it.
    const QImage blank = frame(viewer);
    QVERIFY(!blank.isNull());
    QCOMPARE(distinctColors(blank), 1);
    // So is what the widget shows on screen, not only a fresh render.
    auto* view = viewer->findChild<QWidget*>(QStringLiteral("view"));
    QCOMPARE(distinctColors(view->grab().toImage()), 1);

    // Opening a model again draws it.
    QVERIFY(window->openModel(kModel));
    QTest::qWait(200);
    QVERIFY(distinctColors(frame(viewer)) > 20);
  }
};

int main(int argc, char** argv) {
  LayoutTest tests;
  return testing::runTests(tests, argc, argv);
}

#include "LayoutTest.moc"
