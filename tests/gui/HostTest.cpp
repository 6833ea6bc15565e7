// The host with its built-in tools on the shipped model: the viewer's sliders,
// picking and undo, several models, saving and crash recovery.
#include <signal.h>

#include <QAbstractButton>
#include <QAction>
#include <QDockWidget>
#include <QFile>
#include <QMessageBox>
#include <QOpenGLWidget>
#include <QProcess>
#include <QSlider>
#include <QTableWidget>
#include <QToolButton>
#include <QMenu>
#include <QUndoStack>
#include <cmath>
#include <iostream>

#include "GuiTestMain.h"
#include "gui/logic/ActiveSession.h"
#include "gui/logic/DocumentSession.h"
#include "common/PluginRegistry.h"
#include "gui/logic/Workspace.h"
#include "gui/widgets/LuaConsole.h"
#include "gui/widgets/MainWindow.h"
#include "reconsim/io/ModelReader.h"
#include "reconsim/model/Units.h"

using namespace reconsim;
using namespace reconsim::gui;

namespace {

const QString kModel = QStringLiteral(RECONSIM_TEST_MODEL);

// A copy of the shipped model's joint and muscle files (no bones) in `folder`.
QString copyModel(const QString& folder) {
  QDir().mkpath(folder);
  const QString from = kModel + QStringLiteral("/lower_limb_1990");
  QFile::copy(from + QStringLiteral(".jnt"), folder + QStringLiteral("/lower_limb_1990.jnt"));
  QFile::copy(from + QStringLiteral(".msl"), folder + QStringLiteral("/lower_limb_1990.msl"));
  return folder + QStringLiteral("/lower_limb_1990.jnt");
}

QByteArray readAll(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

double tendonSlack(const DocumentSession& d, const char* muscle) {
  return d.model().parameter(d.model().find_muscle(muscle), MuscleParameter::TendonSlackLength);
}

}  // namespace

class HostTest : public QObject {
  Q_OBJECT

 private:
  PluginRegistry plugins_;
  std::unique_ptr<MainWindow> window_;
  DocumentSession* document_ = nullptr;

  QWidget* viewer() const { return window_->toolWidget(QStringLiteral("viewer")); }
  QOpenGLWidget* view() const {
    return viewer()->findChild<QOpenGLWidget*>(QStringLiteral("view"));
  }
  QImage frame() const {
    QImage image;
    QMetaObject::invokeMethod(viewer(), "grabFrame", Q_RETURN_ARG(QImage, image));
    return image;
  }
  int knee() const { return document_->model().find_coordinate("knee_angle"); }

 private slots:
  void init() {
    plugins_.discover(pluginSearchPath({}));
    GuiOptions options;
    window_ = std::make_unique<MainWindow>(options, plugins_);
    window_->setInteractive(false);
    document_ = window_->openModel(kModel);
    QVERIFY2(document_, qPrintable(window_->lastError()));
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    QTest::qWait(200);
  }

  void cleanup() { window_.reset(); }

  void startsWithViewerAndExample() {
    QVERIFY(plugins_.find(QStringLiteral("viewer")));
    QVERIFY(plugins_.find(QStringLiteral("moment_table")));
    QVERIFY(viewer());
    auto* table = window_->toolWidget(QStringLiteral("moment_table"))->findChild<QTableWidget*>();
    QVERIFY(table);
    QCOMPARE(table->rowCount(), 44);
    QCOMPARE(window_->workspace()->count(), 1);
    QCOMPARE(window_->session()->modelName(), document_->modelName());
    // The view draws the model: not a single color.
    const QImage image = frame();
    QVERIFY(!image.isNull());
    QSet<QRgb> colors;
    for (int y = 0; y < image.height(); y += 7) {
      for (int x = 0; x < image.width(); x += 7) colors.insert(image.pixel(x, y));
    }
    QVERIFY2(colors.size() > 20, qPrintable(QString::number(colors.size())));
  }

  void kneeSliderMovesKneeAndImage() {
    auto* slider = viewer()->findChild<QSlider*>(QStringLiteral("slider.knee_angle"));
    QVERIFY(slider);
    const QImage before = frame();
    auto* table = window_->toolWidget(QStringLiteral("moment_table"))->findChild<QTableWidget*>();
    const QString armBefore = table->item(document_->model().find_muscle("BIFEMSH"), 1)->text();
    // A drag: press, move, release.
    slider->setSliderDown(true);
    slider->setValue(-600);  // tenths of a degree
    QTest::qWait(50);
    QVERIFY(std::abs(document_->state().q[knee()] - degrees_to_radians(-60.0)) < 1e-9);
    QCOMPARE(document_->undoStack()->count(), 0);  // dragging is not an edit yet
    slider->setSliderDown(false);
    QCOMPARE(document_->undoStack()->count(), 1);  // letting go is
    QVERIFY(std::abs(document_->model().coordinates[knee()].default_value -
                     degrees_to_radians(-60.0)) < 1e-9);
    const QImage after = frame();
    QCOMPARE(after.size(), before.size());
    int changed = 0;
    for (int y = 0; y < after.height(); ++y) {
      for (int x = 0; x < after.width(); ++x) changed += after.pixel(x, y) != before.pixel(x, y);
    }
    QVERIFY2(changed > 500, qPrintable(QString::number(changed)));
    // The example tool follows the pose live.
    QVERIFY(table->item(document_->model().find_muscle("BIFEMSH"), 1)->text() != armBefore);
  }

  void undoReturnsPose() {
    auto* slider = viewer()->findChild<QSlider*>(QStringLiteral("slider.knee_angle"));
    const double start = document_->state().q[knee()];
    slider->setSliderDown(true);
    slider->setValue(-450);
    slider->setSliderDown(false);
    QVERIFY(std::abs(document_->state().q[knee()] - degrees_to_radians(-45.0)) < 1e-9);
    document_->undoStack()->undo();
    QCOMPARE(document_->state().q[knee()], start);
    QCOMPARE(slider->value(), static_cast<int>(std::lround(radians_to_degrees(start) * 10)));
    QVERIFY(!document_->isModified());
    document_->undoStack()->redo();
    QVERIFY(std::abs(document_->state().q[knee()] - degrees_to_radians(-45.0)) < 1e-9);
    QVERIFY(
        document_->procedure().contains(QStringLiteral("m:set_coordinate(\"knee_angle\", -45)")));
  }

  void pickingSelectsMuscle() {
    QVERIFY(document_->selectedMuscle() < 0);
    // Click halfway between two points of a muscle's path, where it is drawn.
    const Model& model = document_->model();
    int picked = 0;
    for (const char* name : {"SOL", "VASLAT", "RF", "TIBANT", "GMAX2"}) {
      const int m = model.find_muscle(name);
      QVERIFY(m >= 0);
      QPointF a, b;
      QMetaObject::invokeMethod(viewer(), "screenPosition", Q_RETURN_ARG(QPointF, a), Q_ARG(int, m),
                                Q_ARG(int, 0));
      QMetaObject::invokeMethod(viewer(), "screenPosition", Q_RETURN_ARG(QPointF, b), Q_ARG(int, m),
                                Q_ARG(int, static_cast<int>(model.muscles[m].points.size()) - 1));
      if (a.x() < 0 || b.x() < 0) continue;
      const QPoint click = ((a + b) / 2).toPoint();
      if (!view()->rect().contains(click)) continue;
      QTest::mouseClick(view(), Qt::LeftButton, Qt::NoModifier, click);
      if (document_->selectedMuscle() < 0) continue;
      ++picked;
      if (document_->selectedMuscle() == m) break;
    }
    QVERIFY(picked > 0);
    const int selected = document_->selectedMuscle();
    QVERIFY(selected >= 0);
    QCOMPARE(window_->session()->selectedMuscle(), selected);
    // A path point: click exactly on one.
    const int m = model.find_muscle("SOL");
    QPointF p;
    QMetaObject::invokeMethod(viewer(), "screenPosition", Q_RETURN_ARG(QPointF, p), Q_ARG(int, m),
                              Q_ARG(int, 0));
    QTest::mouseClick(view(), Qt::LeftButton, Qt::NoModifier, p.toPoint());
    QVERIFY(document_->selectedMuscle() >= 0);
    QVERIFY(document_->selectedPathPoint() >= 0);
    // A click on empty space clears the selection.
    QTest::mouseClick(view(), Qt::LeftButton, Qt::NoModifier, QPoint(2, 2));
    QCOMPARE(document_->selectedMuscle(), -1);
  }

  void jointFileKeysMoveCoordinate() {
    // A copy of the model whose joint file gives the knee the keys k (up) and j (down).
    const QString file = copyModel(testing::scratch().path() + "/keys");
    QByteArray text = readAll(file);
    text.replace("begingencoord knee_angle", "begingencoord knee_angle\nkeys k j");
    QFile out(file);
    QVERIFY(out.open(QIODevice::WriteOnly | QIODevice::Truncate));
    out.write(text);
    out.close();
    DocumentSession* d = window_->openModel(file);
    QVERIFY2(d, qPrintable(window_->lastError()));
    const int c = d->model().find_coordinate("knee_angle");
    QCOMPARE(d->model().coordinates[c].keys.size(), std::size_t{2});
    // Held for a while: the knee flexes step by step; let go: one recorded edit.
    QTest::keyPress(view(), Qt::Key_J, Qt::NoModifier);
    QTest::qWait(200);
    QTest::keyRelease(view(), Qt::Key_J, Qt::NoModifier);
    const double flexed = d->state().q[c];
    QVERIFY2(flexed < degrees_to_radians(-2.0), qPrintable(QString::number(flexed)));
    QCOMPARE(d->undoStack()->count(), 1);
    QCOMPARE(d->model().coordinates[c].default_value, flexed);
    QTest::keyClick(view(), Qt::Key_K);
    QVERIFY(d->state().q[c] > flexed);
    // Other keys (VTK's own w, s, e, ...) do nothing to the model.
    const double now = d->state().q[c];
    QTest::keyClick(view(), Qt::Key_E);
    QCOMPARE(d->state().q[c], now);
    QVERIFY(window_->isVisible());
  }

  void opensimModelOpensAndSavesAsOpenSim() {
    // File > Open takes an .osim; Save As with an .osim name writes one, and
    // saving never goes over the OpenSim file without asking (tested through saveAs).
    const QString gait = QStringLiteral(RECONSIM_SHARED_DATA_DIR) +
                         QStringLiteral("/opensim-models/gait2392_simbody.osim");
    if (!QFileInfo::exists(gait)) QSKIP("the OpenSim models are absent");
    DocumentSession* d = window_->openModel(gait);
    QVERIFY2(d, qPrintable(window_->lastError()));
    QVERIFY(d->model().find_coordinate("knee_angle_r") >= 0);
    QCOMPARE(d->model().muscles.size(), std::size_t{92});
    const QString out = testing::scratch().path() + QStringLiteral("/gait_back.osim");
    d->saveAs(out);
    QCOMPARE(d->jointFile(), QFileInfo(out).absoluteFilePath());
    const Model back = load_model(out.toStdString()).model;
    QCOMPARE(back.muscles.size(), std::size_t{92});
    QVERIFY(back.find_muscle("soleus_r") >= 0);
    QVERIFY(QFileInfo::exists(gait));
  }

  void arm26WrapsShowAndHidePerSegment() {
    // arm26's four wrap surfaces are drawn (three on the humerus, one on the
    // shoulder's base); the viewer's Wraps menu hides a segment's, or all.
    const QString arm = QStringLiteral(RECONSIM_SHARED_DATA_DIR) +
                        QStringLiteral("/opensim-models/arm26.osim");
    if (!QFileInfo::exists(arm)) QSKIP("the OpenSim models are absent");
    DocumentSession* d = window_->openModel(arm);
    QVERIFY2(d, qPrintable(window_->lastError()));
    QCOMPARE(d->model().wrap_objects.size(), std::size_t{4});
    window_->resize(1600, 1000);
    QTest::qWait(300);
    auto shown = [this] {
      int n = -1;
      QMetaObject::invokeMethod(viewer(), "shownWrapCount", Q_RETURN_ARG(int, n));
      return n;
    };
    // The wraps' cyan: green and blue well above red (the background is gray-blue).
    auto cyanPixels = [this] {
      const QImage image = frame();
      int n = 0;
      for (int y = 0; y < image.height(); y += 2) {
        for (int x = 0; x < image.width(); x += 2) {
          const QColor c = image.pixelColor(x, y);
          n += c.green() > c.red() + 45 && c.blue() > c.red() + 45;
        }
      }
      return n;
    };
    QCOMPARE(shown(), 4);
    const int all = cyanPixels();
    QVERIFY2(all > 200, qPrintable(QString::number(all)));
    const QByteArray screenshot = qgetenv("RECONSIM_VIEWER_WRAPS_SCREENSHOT");
    if (!screenshot.isEmpty()) {
      QVERIFY(window_->grab().toImage().save(QString::fromLocal8Bit(screenshot)));
    }
    auto* button = viewer()->findChild<QToolButton*>(QStringLiteral("wraps"));
    QVERIFY(button && button->isEnabled() && button->menu());
    QStringList entries;
    for (QAction* a : button->menu()->actions()) {
      if (!a->isSeparator()) entries << a->text();
    }
    QCOMPARE(entries, (QStringList{QStringLiteral("Show wraps"), QStringLiteral("base (1)"),
                                   QStringLiteral("r_humerus (3)")}));
    QMetaObject::invokeMethod(viewer(), "setSegmentWrapsVisible",
                              Q_ARG(QString, QStringLiteral("r_humerus")), Q_ARG(bool, false));
    QCOMPARE(shown(), 1);
    const int base = cyanPixels();
    QVERIFY2(base < all, qPrintable(QStringLiteral("%1 of %2").arg(base).arg(all)));
    QMetaObject::invokeMethod(viewer(), "setWrapsVisible", Q_ARG(bool, false));
    QCOMPARE(shown(), 0);
    QVERIFY(cyanPixels() <= base);
    QMetaObject::invokeMethod(viewer(), "setWrapsVisible", Q_ARG(bool, true));
    QCOMPARE(shown(), 1);  // the humerus stays hidden
  }

  void luaConsoleSeesCurrentModel() {
    // The console's model is the document's, edits included.
    QVERIFY(document_->apply(RemoveMuscle{"GRA"}));
    auto* console = window_->findChild<LuaConsole*>(QStringLiteral("luaConsole"));
    QVERIFY(console);
    const QString printed = console->run(QStringLiteral(
        "local m = require('reconsim').load_default()\nprint('muscles', #m:muscles())"));
    QCOMPARE(printed, QStringLiteral("muscles\t43"));
    QVERIFY(console->run(QStringLiteral("error('boom')")).contains(QStringLiteral("boom")));
    QCOMPARE(document_->model().muscles.size(), std::size_t{43});  // untouched by scripts
  }

  void twoModelsKeepSeparateUndoStacks() {
    DocumentSession* second = window_->openModel(copyModel(testing::scratch().path() + "/two"));
    QVERIFY(second);
    window_->showDocumentsSideBySide();
    QCOMPARE(window_->workspace()->count(), 2);
    QCOMPARE(window_->workspace()->current(), second);
    const double solFirst = tendonSlack(*document_, "SOL");
    QVERIFY(window_->session()->apply(ChangeTendonLength{"SOL", 0.01, LengthUnit::Metres}));
    QCOMPARE(second->undoStack()->count(), 1);
    QCOMPARE(document_->undoStack()->count(), 0);
    QCOMPARE(tendonSlack(*document_, "SOL"), solFirst);
    window_->workspace()->setCurrent(document_);
    QCOMPARE(window_->session()->modelFolder(), document_->modelFolder());
    QVERIFY(window_->session()->apply(Tenotomy{"GRA", true}));
    QVERIFY(window_->session()->apply(Tenotomy{"GRA", false}));
    QCOMPARE(document_->undoStack()->count(), 2);
    QCOMPARE(second->undoStack()->count(), 1);
    document_->undoStack()->undo();
    document_->undoStack()->undo();
    QVERIFY(!document_->isModified());
    QVERIFY(second->isModified());
    QVERIFY(std::abs(tendonSlack(*second, "SOL") - (solFirst + 0.01)) < 1e-12);
    QVERIFY(window_->closeDocument(second));
    QCOMPARE(window_->workspace()->count(), 1);
    QCOMPARE(window_->workspace()->current(), document_);
  }

  void closingModifiedModelAsks() {
    QVERIFY(document_->apply(Tenotomy{"GRA", true}));
    window_->autosaveNow();
    QCOMPARE(QDir(window_->recovery().folder()).entryList(QDir::Dirs | QDir::NoDotAndDotDot).size(),
             1);
    window_->setInteractive(true);
    auto answer = [](QMessageBox::StandardButton button) {
      QTimer::singleShot(300, [button] {
        if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
          box->button(button)->click();
        }
      });
    };
    answer(QMessageBox::Cancel);
    QVERIFY(!window_->closeDocument(document_));
    QCOMPARE(window_->workspace()->count(), 1);
    answer(QMessageBox::Discard);
    QVERIFY(window_->closeDocument(document_));
    QCOMPARE(window_->workspace()->count(), 0);
    QVERIFY(!window_->session()->hasModel());
    // Closed without saving: its autosave goes too.
    QCOMPARE(QDir(window_->recovery().folder()).entryList(QDir::Dirs | QDir::NoDotAndDotDot).size(),
             0);
    window_->setInteractive(false);
  }

  void exportsProcedureAndImage() {
    // Edits from the tools land in the procedure, which replays them as Lua.
    auto* slider = viewer()->findChild<QSlider*>(QStringLiteral("slider.knee_angle"));
    slider->setSliderDown(true);
    slider->setValue(-300);
    slider->setSliderDown(false);
    QVERIFY(window_->session()->apply(ChangeTendonLength{"SOL", 0.01, LengthUnit::Metres}));
    const QString lua = testing::scratch().path() + QStringLiteral("/procedure.lua");
    QVERIFY(window_->exportProcedureTo(lua));
    const QByteArray text = readAll(lua);
    QVERIFY2(text.contains("m:set_coordinate(\"knee_angle\", -30)"), text.constData());
    QVERIFY2(text.contains("m:lengthen_tendon(\"SOL\", 0.01)"), text.constData());
    const QString png = testing::scratch().path() + QStringLiteral("/model.png");
    QVERIFY2(window_->exportImageTo(png), qPrintable(window_->lastError()));
    QCOMPARE(QImage(png).size(), QSize(1600, 1200));
  }

  void layoutIsRestored() {
    // The application's own settings (in the test's XDG_CONFIG_HOME); LayoutTest
    // has the details.
    auto* table = window_->findChild<QDockWidget*>(QStringLiteral("tool.moment_table"));
    QVERIFY(table && table->toggleViewAction()->isChecked());
    table->close();
    window_->resize(1000, 700);
    QVERIFY(window_->close());  // saves the layout (QSettings)
    window_ = std::make_unique<MainWindow>(GuiOptions{}, plugins_);
    window_->setInteractive(false);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    QCOMPARE(window_->size(), QSize(1000, 700));
    QVERIFY(window_->layoutRestored());
    QVERIFY(!window_->findChild<QDockWidget*>(QStringLiteral("tool.moment_table"))
                 ->toggleViewAction()
                 ->isChecked());
    QVERIFY(window_->findChild<QDockWidget*>(QStringLiteral("dock.models"))
                ->toggleViewAction()
                ->isChecked());
    QCOMPARE(window_->centralWidget(), viewer());
  }

  void failingSaveKeepsOriginal() {
    const QString file = copyModel(testing::scratch().path() + "/save");
    DocumentSession* d = window_->openModel(file);
    QVERIFY(d);
    const QByteArray original = readAll(file);
    const QByteArray originalMuscles = readAll(d->muscleFile());
    QVERIFY(d->apply(ChangeTendonLength{"SOL", 0.02, LengthUnit::Metres}));
    // A folder in the joint file's place makes the save fail before anything is
    // written (the writer's temporary files have unique names: nothing else blocks it).
    const QString moved = file + QStringLiteral(".moved");
    QVERIFY(QFile::rename(file, moved));
    QVERIFY(QDir().mkpath(file + QStringLiteral("/blocked")));
    QVERIFY(!window_->saveDocument(d));
    QVERIFY(!window_->lastError().isEmpty());
    QCOMPARE(readAll(d->muscleFile()), originalMuscles);
    QVERIFY(d->isModified());
    QVERIFY(QDir(file).removeRecursively());
    QVERIFY(QFile::rename(moved, file));
    QCOMPARE(readAll(file), original);
    // Out of the way, the save works and the model reads back with the edit.
    QVERIFY(window_->saveDocument(d));
    QVERIFY(!d->isModified());
    auto reread = DocumentSession::open(file);
    QVERIFY(std::abs(tendonSlack(*reread, "SOL") - tendonSlack(*d, "SOL")) < 1e-12);
  }

  void killedHostOffersEditBack() {
    const QString recovery = testing::scratch().path() + QStringLiteral("/crash-recovery");
    const QString file = copyModel(testing::scratch().path() + "/crash");
    // A second host process makes an edit, autosaves, and is killed.
    QProcess child;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("RECONSIM_RECOVERY_DIR"), recovery);
    env.insert(QStringLiteral("RECONSIM_AUTOSAVE_SECONDS"), QStringLiteral("1"));
    child.setProcessEnvironment(env);
    child.start(QCoreApplication::applicationFilePath(), {QStringLiteral("--child-edit"), file});
    QVERIFY(child.waitForStarted());
    bool autosaved = false;
    for (int i = 0; i < 100 && !autosaved; ++i) {
      child.waitForReadyRead(200);
      autosaved = child.readAllStandardOutput().contains("autosaved");
      if (!autosaved) {
        autosaved = QDir(recovery).entryList(QDir::Dirs | QDir::NoDotAndDotDot).size() == 1 &&
                    QFile::exists(recovery + "/" +
                                  QDir(recovery).entryList(QDir::Dirs | QDir::NoDotAndDotDot)[0] +
                                  "/info.json");
      }
    }
    QVERIFY(autosaved);
    ::kill(static_cast<pid_t>(child.processId()), SIGKILL);
    QVERIFY(child.waitForFinished(5000));

    // The next start offers the edit back; the user says yes.
    window_.reset();
    GuiOptions options;
    options.recoveryFolder = recovery;
    window_ = std::make_unique<MainWindow>(options, plugins_);
    window_->show();
    QCOMPARE(window_->recovery().pending().size(), std::size_t{1});
    bool asked = false;
    QTimer::singleShot(300, [&] {
      auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
      if (!box) return;
      asked = box->text().contains(QStringLiteral("lower_limb_1990.jnt"));
      box->button(QMessageBox::Yes)->click();
    });
    QCOMPARE(window_->offerRecovery(RecoveryPolicy::Ask), 1);
    QVERIFY(asked);
    DocumentSession* restored = window_->workspace()->current();
    QVERIFY(restored);
    QCOMPARE(restored->jointFile(), QFileInfo(file).absoluteFilePath());
    QVERIFY(restored->isModified());
    auto pristine = DocumentSession::open(file);
    QVERIFY(std::abs(tendonSlack(*restored, "SOL") - (tendonSlack(*pristine, "SOL") + 0.015)) <
            1e-9);
    QVERIFY(window_->recovery().pending().empty());
    window_->setInteractive(false);
  }
};

// The child of killedHostOffersEditBack: opens the model, edits it, autosaves and
// waits to be killed.
static int childEdit(int argc, char** argv) {
  std::unique_ptr<render::PrivateDisplay> display;
  if (!render::PrivateDisplay::display_available())
    display = std::make_unique<render::PrivateDisplay>();
  prepareApplication();
  HostApplication app(argc, argv);
  PluginRegistry none;
  GuiOptions options;
  MainWindow window(options, none);
  window.setInteractive(false);
  DocumentSession* d = window.openModel(QString::fromLocal8Bit(argv[2]));
  if (!d || !d->apply(ChangeTendonLength{"SOL", 0.015, LengthUnit::Metres})) return 2;
  window.show();
  QTimer::singleShot(1500, [] { std::cout << "autosaved" << std::endl; });
  return app.exec();
}

int main(int argc, char** argv) {
  if (argc >= 3 && std::strcmp(argv[1], "--child-edit") == 0) return childEdit(argc, argv);
  HostTest tests;
  return testing::runTests(tests, argc, argv);
}

#include "HostTest.moc"
