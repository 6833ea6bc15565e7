// Loading plugins: a plugin for another API version and a corrupt library are
// refused with their reasons while the host runs on; an exception escaping a
// tool's slot or event handler is caught at the boundary and reported.
#include <QDockWidget>
#include <QFile>
#include <QLabel>
#include <QTableWidget>

#include "GuiTestMain.h"
#include "gui/logic/DocumentSession.h"
#include "common/PluginRegistry.h"
#include "gui/logic/ProblemLog.h"
#include "gui/widgets/MainWindow.h"
#include "gui/widgets/PluginsDialog.h"

using namespace reconsim;
using namespace reconsim::gui;

namespace {
const QString kModel = QStringLiteral(RECONSIM_TEST_MODEL);

const PluginRecord* byFile(const PluginRegistry& r, const QString& name) {
  for (const PluginRecord& p : r.plugins()) {
    if (p.file.endsWith(name)) return &p;
  }
  return nullptr;
}
}  // namespace

class PluginTest : public QObject {
  Q_OBJECT

 private:
  QString badFolder_;

 private slots:
  void initTestCase() {
    badFolder_ = testing::scratch().path() + QStringLiteral("/bad");
    QDir().mkpath(badFolder_);
    QVERIFY(QFile::copy(QStringLiteral(RECONSIM_WRONG_API_PLUGIN),
                        badFolder_ + QStringLiteral("/libwrong_api.so")));
    QFile corrupt(badFolder_ + QStringLiteral("/libcorrupt.so"));
    QVERIFY(corrupt.open(QIODevice::WriteOnly));
    corrupt.write(
        "\x7f"
        "ELF this is not a shared library at all",
        43);
    corrupt.close();
  }

  void wrongApiAndCorruptAreRefused() {
    PluginRegistry registry;
    registry.discover(pluginSearchPath({badFolder_}));
    const PluginRecord* wrong = byFile(registry, QStringLiteral("libwrong_api.so"));
    QVERIFY(wrong);
    QVERIFY(!wrong->loaded);
    QCOMPARE(wrong->name, QStringLiteral("Wrong API plugin"));
    QVERIFY2(wrong->reason.contains(QStringLiteral("API 2.0")), qPrintable(wrong->reason));
    const PluginRecord* corrupt = byFile(registry, QStringLiteral("libcorrupt.so"));
    QVERIFY(corrupt);
    QVERIFY(!corrupt->loaded);
    QVERIFY2(corrupt->reason.contains(QStringLiteral("metadata")), qPrintable(corrupt->reason));
    // The good ones load all the same, and the host runs with them.
    QVERIFY(registry.find(QStringLiteral("viewer")));
    MainWindow window(GuiOptions{}, registry);
    window.setInteractive(false);
    QVERIFY(window.openModel(kModel));
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.toolWidget(QStringLiteral("viewer")));
    QVERIFY(!window.toolWidget(QStringLiteral("wrong_api")));
    // Help > Plugins lists each with its reason.
    PluginsDialog dialog(registry, pluginSearchPath({badFolder_}), &window);
    auto* table = dialog.findChild<QTableWidget*>(QStringLiteral("pluginTable"));
    QVERIFY(table);
    QStringList statuses;
    for (int r = 0; r < table->rowCount(); ++r) statuses += table->item(r, 3)->text();
    QVERIFY(statuses.filter(QStringLiteral("refused: built for tool API 2.0")).size() == 1);
    QVERIFY(statuses.filter(QStringLiteral("refused: cannot read the plugin metadata")).size() ==
            1);
    QVERIFY(registry.summary().filter(QStringLiteral("libcorrupt.so")).size() == 1);
  }

  void duplicateIdIsRefused() {
    PluginRegistry registry;
    const QStringList path = pluginSearchPath({});
    registry.discover(path);
    registry.discover(path);
    int refused = 0;
    for (const PluginRecord& r : registry.plugins()) {
      refused += !r.loaded && r.reason.contains(QStringLiteral("already loaded"));
    }
    QCOMPARE(refused, registry.loadedCount());
  }

  void exceptionsFromToolsAreReported() {
    PluginRegistry registry;
    registry.examine(QStringLiteral(RECONSIM_THROWING_PLUGIN));
    QVERIFY(registry.find(QStringLiteral("throwing")));
    MainWindow window(GuiOptions{}, registry);
    window.setInteractive(false);
    DocumentSession* d = window.openModel(kModel);
    QVERIFY(d);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    const int before = ProblemLog::instance().entries().size();
    d->setCoordinate(d->model().find_coordinate("knee_angle"), -0.5);  // its slot throws
    QCOMPARE(d->state().q[d->model().find_coordinate("knee_angle")], -0.5);
    QVERIFY(ProblemLog::instance().entries().size() > before);
    QVERIFY(
        ProblemLog::instance().entries().last().contains(QStringLiteral("pose changed (test)")));
    // From an event handler, through the application's notify().
    auto* label = window.toolWidget(QStringLiteral("throwing"));
    QVERIFY(label);
    label->parentWidget()->show();
    QTest::mouseClick(label, Qt::LeftButton);
    QVERIFY(ProblemLog::instance().entries().last().contains(QStringLiteral("clicked (test)")));
    // Still running: an edit goes through.
    QVERIFY(d->apply(ChangeTendonLength{"SOL", 0.01, LengthUnit::Metres}));
  }
};

int main(int argc, char** argv) {
  PluginTest tests;
  return testing::runTests(tests, argc, argv);
}

#include "PluginTest.moc"
