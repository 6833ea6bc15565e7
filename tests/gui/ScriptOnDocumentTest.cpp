// A script run from the GUI edits the open document: what
// Scripts > Run and the Lua console do to rs.document() is one undo step of the
// document, in its procedure log and seen by the tools; Edit > Undo takes it
// back; a failing script changes nothing; what a script prints reaches the
// console. rs.load_default() stays an independent copy. File > Export procedure
// writes a script that `reconsim run FILE --out DIR` replays to the same model
// (item 9).
#include <QAction>
#include <QDockWidget>
#include <QFile>
#include <QProcess>
#include <QTableWidget>
#include <QUndoStack>
#include <cmath>

#include "GuiTestMain.h"
#include "ToolTestSupport.h"
#include "gui/logic/ActiveSession.h"
#include "gui/logic/DocumentSession.h"
#include "common/PluginRegistry.h"
#include "gui/widgets/LuaConsole.h"
#include "gui/widgets/MainWindow.h"
#include "reconsim/io/ModelReader.h"
#include "reconsim/model/Units.h"

using namespace reconsim;
using namespace reconsim::gui;
using namespace reconsim::gui::testing;

namespace {

const QString kModel = QStringLiteral(RECONSIM_TEST_MODEL);

double tendonSlack(const DocumentSession& d, const char* muscle) {
  return d.model().parameter(d.model().find_muscle(muscle), MuscleParameter::TendonSlackLength);
}

bool writeText(const QString& path, const QByteArray& text) {
  QFile f(path);
  return f.open(QIODevice::WriteOnly | QIODevice::Truncate) && f.write(text) == text.size();
}

}  // namespace

class ScriptOnDocumentTest : public QObject {
  Q_OBJECT

 private:
  PluginRegistry plugins_;
  std::unique_ptr<MainWindow> window_;
  DocumentSession* document_ = nullptr;
  Model loaded_;

  LuaConsole* console() const { return window_->findChild<LuaConsole*>(QStringLiteral("luaConsole")); }
  int tableRows() const {
    auto* table = window_->toolWidget(QStringLiteral("moment_table"))->findChild<QTableWidget*>();
    return table ? table->rowCount() : -1;
  }
  QString folder(const QString& name) const {
    const QString path = scratch().path() + QLatin1Char('/') + name;
    QDir().mkpath(path);
    return path;
  }
  void undoFromMenu() {
    auto* undo = window_->findChild<QAction*>(QStringLiteral("action.undo"));
    QVERIFY(undo && undo->isEnabled());
    undo->trigger();
  }

 private slots:
  void initTestCase() {
    // The shipped model is the one the tests open (the test programs do not sit
    // where the host looks for its resources).
    qputenv("RECONSIM_RESOURCE_DIR", QDir(kModel + QStringLiteral("/../..")).absolutePath().toLocal8Bit());
  }

  void init() {
    plugins_.discover(pluginSearchPath({}));
    QVERIFY(plugins_.find(QStringLiteral("moment_table")));
    GuiOptions options;
    options.settingsFile = scratch().path() + QStringLiteral("/settings.ini");
    window_ = std::make_unique<MainWindow>(options, plugins_);
    window_->setInteractive(false);
    document_ = window_->openModel(kModel);
    QVERIFY2(document_, qPrintable(window_->lastError()));
    loaded_ = document_->model();
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
  }

  void cleanup() { window_.reset(); }

  void scriptsRunEditsTheDocument() {
    const QString dir = folder(QStringLiteral("run"));
    const QString script = dir + QStringLiteral("/edit.lua");
    QVERIFY(writeText(script,
                      "local rs = require('reconsim')\n"
                      "local m = rs.document()\n"
                      "m:lengthen_tendon('SOL', 0.01)\n"
                      "m:remove_muscle('GRA')\n"
                      "m:tenotomy('RF')\n"
                      "m:undo()  -- net of undo: the tenotomy is not the document's\n"
                      "local copy = rs.load_default()\n"
                      "copy:remove_muscle('SAR')  -- an independent model\n"
                      "print('muscles', #m:muscles(), #copy:muscles())\n"
                      "rs.write_json('count.json', {muscles = #m:muscles()})  -- into --out\n"));
    const double sol = tendonSlack(*document_, "SOL");
    QCOMPARE(tableRows(), 44);
    QVERIFY2(window_->runScriptFile(script, dir + QStringLiteral("/out")),
             qPrintable(window_->lastError()));

    // The document has the script's edits, as one undo step, in its procedure.
    const Model& model = document_->model();
    QCOMPARE(model.muscles.size(), std::size_t{43});
    QCOMPARE(model.find_muscle("GRA"), -1);
    QVERIFY(model.find_muscle("SAR") >= 0);
    QVERIFY(std::abs(tendonSlack(*document_, "SOL") - (sol + 0.01)) < 1e-12);
    QCOMPARE(document_->undoStack()->count(), 1);
    QVERIFY(document_->isModified());
    const QString procedure = document_->procedure();
    QVERIFY2(procedure.contains(QStringLiteral("m:lengthen_tendon(\"SOL\", 0.01)")),
             qPrintable(procedure));
    QVERIFY2(procedure.contains(QStringLiteral("m:remove_muscle(\"GRA\")")), qPrintable(procedure));
    QVERIFY2(!procedure.contains(QStringLiteral("tenotomy")), qPrintable(procedure));
    // The tools were told: the moment table lists 43 muscles.
    QCOMPARE(tableRows(), 43);
    // What it printed is in the console (opened for it); what it wrote, in the
    // folder chosen for it.
    QVERIFY(window_->findChild<QDockWidget*>(QStringLiteral("dock.luaConsole"))->isVisible());
    QVERIFY2(console()->output().contains(QStringLiteral("muscles\t43\t43")),
             qPrintable(console()->output()));
    QVERIFY(QFileInfo::exists(dir + QStringLiteral("/out/count.json")));

    // Edit > Undo takes the whole run back.
    undoFromMenu();
    QVERIFY2(differences(loaded_, document_->model()).isEmpty(),
             qPrintable(differences(loaded_, document_->model())));
    QVERIFY(!document_->procedure().contains(QStringLiteral("lengthen_tendon")));
    QCOMPARE(tableRows(), 44);
    QVERIFY(!document_->isModified());
    // And redo brings it again.
    document_->undoStack()->redo();
    QCOMPARE(document_->model().muscles.size(), std::size_t{43});
    QVERIFY(std::abs(tendonSlack(*document_, "SOL") - (sol + 0.01)) < 1e-12);
  }

  void consoleEditsTheDocument() {
    QVERIFY(console());
    QVERIFY(document_->apply(ChangeTendonLength{"TIBANT", 0.005, LengthUnit::Metres}));
    const QString printed = console()->run(QStringLiteral(
        "local m = require('reconsim').document()\n"
        "m:set_coordinate('knee_angle', -40)\n"
        "m:lengthen_tendon('MEDGAS', 0.02)\n"
        "print('set')"));
    QCOMPARE(printed, QStringLiteral("set"));
    QCOMPARE(document_->undoStack()->count(), 2);
    const int knee = document_->model().find_coordinate("knee_angle");
    // The recorded pose is the document's pose too.
    QVERIFY(std::abs(document_->state().q[knee] - degrees_to_radians(-40.0)) < 1e-12);
    QVERIFY(document_->procedure().contains(QStringLiteral("m:lengthen_tendon(\"MEDGAS\", 0.02)")));
    // The console's chunk saw the earlier edit of the document.
    const QString seen = console()->run(QStringLiteral(
        "local m = require('reconsim').document()\n"
        "print(m:get('knee_angle'), string.format('%.9f', m:muscle('MEDGAS').tendon_slack_length))"));
    QCOMPARE(seen, QStringLiteral("-40.0\t%1").arg(tendonSlack(*document_, "MEDGAS"), 0, 'f', 9));
    QCOMPARE(document_->undoStack()->count(), 2);  // a run without edits adds no step

    undoFromMenu();
    QCOMPARE(document_->undoStack()->index(), 1);
    QCOMPARE(document_->state().q[knee], loaded_.coordinates[knee].default_value);
    QVERIFY(!document_->procedure().contains(QStringLiteral("MEDGAS")));
    QVERIFY(document_->procedure().contains(QStringLiteral("TIBANT")));
  }

  void failingScriptLeavesTheDocument() {
    const QString printed = console()->run(QStringLiteral(
        "local m = require('reconsim').document()\n"
        "m:remove_muscle('GRA')\n"
        "print('before the error')\n"
        "error('boom')"));
    QVERIFY2(printed.contains(QStringLiteral("before the error")), qPrintable(printed));
    QVERIFY2(printed.contains(QStringLiteral("boom")), qPrintable(printed));
    QCOMPARE(document_->undoStack()->count(), 0);
    QVERIFY(document_->model().find_muscle("GRA") >= 0);

    const QString dir = folder(QStringLiteral("bad"));
    QVERIFY(writeText(dir + QStringLiteral("/bad.lua"),
                      "require('reconsim').document():lengthen_tendon('NOSUCH', 0.01)\n"));
    QVERIFY(!window_->runScriptFile(dir + QStringLiteral("/bad.lua"), dir));
    QVERIFY2(window_->lastError().contains(QStringLiteral("NOSUCH")), qPrintable(window_->lastError()));
    QCOMPARE(document_->undoStack()->count(), 0);
    QVERIFY(console()->output().contains(QStringLiteral("NOSUCH")));
  }

  // Exports the current document's procedure, replays it with `reconsim run`
  // (and `extra` arguments), and compares the result with the document as the GUI
  // saves it.
  void exportAndReplay(const QString& name, const QStringList& extra) {
    const QString dir = folder(name);
    const QString lua = dir + QStringLiteral("/saved.lua");
    QVERIFY2(window_->exportProcedureTo(lua), qPrintable(window_->lastError()));
    QProcess run;
    run.setProcessChannelMode(QProcess::MergedChannels);
    run.setWorkingDirectory(scratch().path());
    run.start(QStringLiteral(RECONSIM_EXECUTABLE),
              QStringList{QStringLiteral("run"), lua, QStringLiteral("--out"),
                          dir + QStringLiteral("/out")} +
                  extra);
    QVERIFY(run.waitForFinished(60000));
    const QByteArray output = run.readAll();
    QVERIFY2(run.exitStatus() == QProcess::NormalExit && run.exitCode() == 0, output.constData());
    const QString replayed = dir + QStringLiteral("/out/model.jnt");
    QVERIFY2(QFileInfo::exists(replayed), output.constData());
    QVERIFY(window_->saveDocumentAs(document_, dir + QStringLiteral("/gui/model.jnt")));
    const Model fromGui = load_model((dir + QStringLiteral("/gui/model.jnt")).toStdString()).model;
    const Model fromReplay = load_model(replayed.toStdString()).model;
    QVERIFY2(differences(fromGui, fromReplay).isEmpty(),
             qPrintable(differences(fromGui, fromReplay)));
  }

  QByteArray savedProcedure(const QString& name) const {
    QFile f(folder(name) + QStringLiteral("/saved.lua"));
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
  }

  void exportedProcedureReplays() {
    // Edits from a tool's path (the session), and from a script.
    QVERIFY(window_->session()->apply(SetCoordinate{"knee_angle", degrees_to_radians(-30.0)}));
    QVERIFY(window_->session()->apply(ChangeTendonLength{"SOL", 0.01, LengthUnit::Metres}));
    QVERIFY(window_->session()->apply(RemoveMuscle{"GRA"}));
    const QString printed = console()->run(QStringLiteral(
        "local m = require('reconsim').document()\n"
        "m:shorten_tendon('TIBANT', 0.004)\n"
        "m:tenotomy('SAR')\n"));
    QVERIFY2(printed.isEmpty(), qPrintable(printed));
    QCOMPARE(document_->undoStack()->count(), 4);

    // The shipped model: the file loads it as load_default(), on any machine.
    exportAndReplay(QStringLiteral("replay"), {});
    QVERIFY(savedProcedure(QStringLiteral("replay")).contains("reconsim.load_default()"));
  }

  void exportedProcedureOfAnotherModelReplays() {
    // A model of the user's: the file loads the files it was opened from, read
    // with --read.
    const QString models = folder(QStringLiteral("mine"));
    const QString joint = models + QStringLiteral("/lower_limb_1990.jnt");
    const QString from = kModel + QStringLiteral("/lower_limb_1990");
    QVERIFY(QFile::copy(from + QStringLiteral(".jnt"), joint));
    QVERIFY(QFile::copy(from + QStringLiteral(".msl"), models + QStringLiteral("/lower_limb_1990.msl")));
    window_->closeDocument(document_);
    document_ = window_->openModel(joint);
    QVERIFY2(document_, qPrintable(window_->lastError()));
    QVERIFY(document_->apply(ChangeTendonLength{"SOL", 0.012, LengthUnit::Metres}));
    exportAndReplay(QStringLiteral("replay-mine"), {QStringLiteral("--read"), models});
    const QByteArray first = savedProcedure(QStringLiteral("replay-mine"));
    QVERIFY2(first.contains("/mine/lower_limb_1990.jnt") &&
                 first.contains("m:lengthen_tendon(\"SOL\", 0.012)"),
             first.constData());

    // Saved over those files, they no longer hold the start: the export writes
    // the starting model beside the script, and the replay still gives the model.
    QVERIFY(window_->saveDocumentAs(document_, joint));
    QVERIFY(document_->apply(Tenotomy{"GRA", true}));
    exportAndReplay(QStringLiteral("replay-saved"), {});
    const QByteArray second = savedProcedure(QStringLiteral("replay-saved"));
    QVERIFY2(second.contains("saved_start/model.jnt") && !second.contains("/mine/"),
             second.constData());
  }
};

int main(int argc, char** argv) {
  ScriptOnDocumentTest tests;
  return testing::runTests(tests, argc, argv);
}

#include "ScriptOnDocumentTest.moc"
