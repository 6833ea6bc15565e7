// Tools that meet only through the session: a knot of the knee's spline dragged
// in the joint editor changes the knee moment-arm curve the open plot maker
// shows, to the engine's values for the edited model, in one update; the plot
// maker's snapshot of before stays, and undo brings the curve back.
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QListWidget>
#include <QMouseEvent>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QTableWidget>
#include <QUndoStack>
#include <algorithm>
#include <cmath>
#include <cstring>

#include "GuiTestMain.h"
#include "ToolTestSupport.h"
#include "gui/logic/ActiveSession.h"
#include "gui/logic/DocumentSession.h"
#include "common/PluginRegistry.h"
#include "gui/widgets/MainWindow.h"
#include "reconsim/model/Units.h"
#include "reconsim/surgery/Operation.h"
#include "reconsim/plot/PlotData.h"

using namespace reconsim;
using namespace reconsim::gui;
using namespace reconsim::gui::testing;

namespace {

const QString kModel = QStringLiteral(RECONSIM_TEST_MODEL);

struct Curve {
  QString label;
  std::vector<double> x, y;
  bool snapshot = false;
};

}  // namespace

class ToolsTogetherTest : public QObject {
  Q_OBJECT

 private:
  PluginRegistry plugins_;
  std::unique_ptr<MainWindow> window_;
  DocumentSession* document_ = nullptr;

  QWidget* plotMaker() const { return window_->toolWidget(QStringLiteral("plot_maker")); }
  QWidget* jointEditor() const {
    QWidget* tool = window_->toolWidget(QStringLiteral("joint_editor"));
    return tool ? tool->findChild<QWidget*>(QStringLiteral("jointEditor")) : nullptr;
  }
  QWidget* spline() const {
    return jointEditor()->findChild<QWidget*>(QStringLiteral("splineView"));
  }
  QPointF knotPixel(int index) const {
    QPointF p;
    QMetaObject::invokeMethod(spline(), "pointPosition", Q_RETURN_ARG(QPointF, p),
                              Q_ARG(int, index));
    return p;
  }
  std::vector<Curve> curves() const {
    QVariantList list;
    QMetaObject::invokeMethod(plotMaker(), "curves", Q_RETURN_ARG(QVariantList, list));
    std::vector<Curve> result;
    for (const QVariant& item : list) {
      const QVariantMap map = item.toMap();
      result.push_back({map.value(QStringLiteral("label")).toString(),
                        toVector(map.value(QStringLiteral("x"))),
                        toVector(map.value(QStringLiteral("y"))),
                        map.value(QStringLiteral("snapshot")).toBool()});
    }
    return result;
  }
  int computeCount() const { return plotMaker()->property("computeCount").toInt(); }

 private slots:
  void init() {
    plugins_.discover(pluginSearchPath({}));
    QVERIFY2(plugins_.find(QStringLiteral("joint_editor")), "the joint editor is not loaded");
    QVERIFY2(plugins_.find(QStringLiteral("plot_maker")), "the plot maker is not loaded");
    window_ = std::make_unique<MainWindow>(GuiOptions{}, plugins_);
    window_->setInteractive(false);
    document_ = window_->openModel(kModel);
    QVERIFY2(document_, qPrintable(window_->lastError()));
    window_->resize(1400, 1000);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    QVERIFY(jointEditor() && plotMaker());
    auto* joints = jointEditor()->findChild<QComboBox*>(QStringLiteral("jointCombo"));
    QVERIFY(joints);
    joints->setCurrentIndex(joints->findText(QStringLiteral("knee")));
    window_->findChild<QDockWidget*>(QStringLiteral("tool.joint_editor"))->raise();
    spline()->setMinimumSize(360, 260);  // big enough to aim at a knot
    QTest::qWait(100);
  }

  void cleanup() { window_.reset(); }

  void kneeSplineDragChangesPlottedMomentArm() {
    // The plot: BIFEMSH's moment arm about the knee over its range (crosses the knee only).
    auto* quantity = plotMaker()->findChild<QComboBox*>(QStringLiteral("quantity"));
    quantity->setCurrentIndex(quantity->findData(QString(to_string(Quantity::MomentArm))));
    auto* coordinate = plotMaker()->findChild<QComboBox*>(QStringLiteral("coordinate"));
    coordinate->setCurrentIndex(coordinate->findText(QStringLiteral("knee_angle")));
    plotMaker()->findChild<QDoubleSpinBox*>(QStringLiteral("from"))->setValue(-120.0);
    plotMaker()->findChild<QDoubleSpinBox*>(QStringLiteral("to"))->setValue(0.0);
    plotMaker()->findChild<QSpinBox*>(QStringLiteral("points"))->setValue(121);
    auto* muscles = plotMaker()->findChild<QListWidget*>(QStringLiteral("muscles"));
    for (int i = 0; i < muscles->count(); ++i) {
      muscles->item(i)->setCheckState(
          muscles->item(i)->text() == QStringLiteral("BIFEMSH") ? Qt::Checked : Qt::Unchecked);
    }
    PlotSpec spec;
    spec.quantity = Quantity::MomentArm;
    spec.coordinate = "knee_angle";
    spec.from = degrees_to_radians(-120.0);
    spec.to = 0.0;
    spec.points = 121;
    spec.muscles = {"BIFEMSH"};
    const std::vector<Curve> before = curves();
    QCOMPARE(before.size(), std::size_t{1});
    const PlotData engineBefore = compute_plot(document_->model(), document_->state(), spec);
    QVERIFY(sameBits(before[0].y, engineBefore.curves[0].y));
    QTest::mouseClick(plotMaker()->findChild<QPushButton*>(QStringLiteral("snapshot")),
                      Qt::LeftButton);

    // The joint editor shows the knee's tx(knee_angle); drag its middle knot up.
    bool shown = false;
    QMetaObject::invokeMethod(jointEditor(), "showFunction", Q_RETURN_ARG(bool, shown),
                              Q_ARG(int, kTx), Q_ARG(int, 0));
    QVERIFY(shown);
    const Model& model = document_->model();
    const int f = model.joints[model.find_joint("knee")].dofs[kTx].terms[0].function;
    const ScalarFunction tx = model.functions[f].curve;
    const int k = static_cast<int>(tx.size()) / 2;
    const QPoint from = knotPixel(k).toPoint();
    QVERIFY(spline()->rect().contains(from));
    const QPoint to = from + QPoint(0, -40);
    const int computed = computeCount();
    QTest::mousePress(spline(), Qt::LeftButton, Qt::NoModifier, from);
    for (int s = 1; s <= 4; ++s) dragTo(spline(), from + (to - from) * s / 4);
    QTest::mouseRelease(spline(), Qt::LeftButton, Qt::NoModifier, to);
    QCOMPARE(document_->undoStack()->count(), 1);
    QVERIFY(model.functions[f].curve.y()[k] > tx.y()[k]);

    // The plot maker's live curve is the engine's for the edited knee, computed once.
    const std::vector<Curve> after = curves();
    QCOMPARE(after.size(), std::size_t{2});
    QCOMPARE(computeCount(), computed + 1);
    const PlotData engineAfter = compute_plot(document_->model(), document_->state(), spec);
    QVERIFY(sameBits(after[0].y, engineAfter.curves[0].y));
    QVERIFY(!sameBits(after[0].y, before[0].y));
    QVERIFY(after[1].snapshot);
    QVERIFY(sameBits(after[1].y, before[0].y));
    // The knot's x, in degrees, is inside the plotted range, and the moment arm
    // changes most between the knot's neighbours.
    std::size_t most = 0;
    for (std::size_t i = 0; i < after[0].y.size(); ++i) {
      if (std::abs(after[0].y[i] - before[0].y[i]) > std::abs(after[0].y[most] - before[0].y[most]))
        most = i;
    }
    const double lo = radians_to_degrees(tx.x()[std::max(k - 1, 0)]);
    const double hi = radians_to_degrees(tx.x()[std::min<int>(k + 1, tx.size() - 1)]);
    QVERIFY2(
        after[0].x[most] >= std::min(lo, hi) && after[0].x[most] <= std::max(lo, hi),
        qPrintable(QStringLiteral("%1 not in [%2, %3]").arg(after[0].x[most]).arg(lo).arg(hi)));

    // Undo in the host: the curve is the one of before, bit for bit.
    document_->undoStack()->undo();
    QVERIFY(sameBits(curves()[0].y, before[0].y));
  }

  // The three tools of section 3.3 at work on the default model, as the README
  // shows them (docs/images/three-tools.png, saved by saveDocsImage): the knee's
  // tx spline in the joint editor, RF's path in the muscle editor, and the
  // plantarflexion and dorsiflexion moments before and after a 1 cm Achilles
  // tendon lengthening in the plot maker (Figure 4.23's comparison). The tools
  // open as tabs beside the viewer; to see three at once the test takes two of
  // them out to the left, as a user drags them.
  void threeToolsOnTheDefaultModel() {
    window_->resize(1600, 1000);
    auto dock = [this](const char* id) {
      return window_->findChild<QDockWidget*>(QStringLiteral("tool.") + id);
    };
    QDockWidget* jointDock = dock("joint_editor");
    QDockWidget* muscleDock = dock("muscle_editor");
    QVERIFY(jointDock && muscleDock && dock("plot_maker"));
    for (QDockWidget* d : {jointDock, muscleDock}) {
      window_->removeDockWidget(d);
      window_->addDockWidget(Qt::LeftDockWidgetArea, d, Qt::Vertical);
      d->show();
    }
    dock("plot_maker")->raise();
    window_->resizeDocks({jointDock}, {430}, Qt::Horizontal);
    window_->resizeDocks({jointDock, muscleDock}, {420, 520}, Qt::Vertical);
    QTest::qWait(100);
    bool shown = false;
    QMetaObject::invokeMethod(jointEditor(), "showFunction", Q_RETURN_ARG(bool, shown),
                              Q_ARG(int, kTx), Q_ARG(int, 0));
    QVERIFY(shown);
    auto* jointScroll = window_->findChild<QScrollArea*>(QStringLiteral("jointEditorScroll"));
    QVERIFY(jointScroll);
    QWidget* muscleTool = window_->toolWidget(QStringLiteral("muscle_editor"));
    QVERIFY(muscleTool);
    QWidget* muscleEditor = muscleTool->findChild<QWidget*>(QStringLiteral("muscleEditor"));
    bool selected = false;
    QMetaObject::invokeMethod(muscleEditor, "selectMuscle", Q_RETURN_ARG(bool, selected),
                              Q_ARG(QString, QStringLiteral("RF")));
    QVERIFY(selected);
    auto* table = muscleEditor->findChild<QTableWidget*>(QStringLiteral("pointTable"));
    QVERIFY(table);
    const Model& model = document_->model();
    QCOMPARE(table->rowCount(),
             static_cast<int>(model.muscles[model.find_muscle("RF")].points.size()));

    auto* quantity = plotMaker()->findChild<QComboBox*>(QStringLiteral("quantity"));
    quantity->setCurrentIndex(quantity->findData(QString(to_string(Quantity::Moment))));
    auto* coordinate = plotMaker()->findChild<QComboBox*>(QStringLiteral("coordinate"));
    coordinate->setCurrentIndex(coordinate->findText(QStringLiteral("ankle_angle")));
    plotMaker()->findChild<QDoubleSpinBox*>(QStringLiteral("from"))->setValue(-30.0);
    plotMaker()->findChild<QDoubleSpinBox*>(QStringLiteral("to"))->setValue(30.0);
    auto* muscles = plotMaker()->findChild<QListWidget*>(QStringLiteral("muscles"));
    for (int i = 0; i < muscles->count(); ++i) muscles->item(i)->setCheckState(Qt::Unchecked);
    auto* groups = plotMaker()->findChild<QListWidget*>(QStringLiteral("groups"));
    QVERIFY(groups);
    for (int i = 0; i < groups->count(); ++i) {
      const QString name = groups->item(i)->text();
      groups->item(i)->setCheckState(
          name == QStringLiteral("ankle_pf") || name == QStringLiteral("ankle_df") ? Qt::Checked
                                                                                  : Qt::Unchecked);
    }
    QTest::qWait(50);
    const std::vector<Curve> before = curves();
    QCOMPARE(before.size(), std::size_t{2});
    bool snapped = false;
    QMetaObject::invokeMethod(plotMaker(), "takeSnapshot", Q_RETURN_ARG(bool, snapped),
                              Q_ARG(QString, QStringLiteral("before")));
    QVERIFY(snapped);
    for (const char* muscle : {"MEDGAS", "LATGAS", "SOL"}) {
      QString error;
      QVERIFY2(window_->session()->apply(ChangeTendonLength{muscle, 0.01}, &error),
               qPrintable(error));
    }
    QTest::qWait(100);
    const std::vector<Curve> after = curves();
    QCOMPARE(after.size(), std::size_t{4});
    // The plantarflexors' curve changes; the dorsiflexors' does not.
    int live = 0;
    for (const Curve& c : after) {
      if (c.snapshot) continue;
      ++live;
      const auto old = std::find_if(before.begin(), before.end(),
                                    [&](const Curve& b) { return b.label == c.label; });
      QVERIFY(old != before.end());
      QCOMPARE(sameBits(c.y, old->y), !c.label.contains(QStringLiteral("ankle_pf")));
    }
    QCOMPARE(live, 2);
    jointScroll->ensureWidgetVisible(spline());

    // Each tool is on screen, not hidden behind another dock.
    for (const char* id : {"joint_editor", "muscle_editor", "plot_maker"}) {
      auto* dock = window_->findChild<QDockWidget*>(QStringLiteral("tool.") + id);
      QVERIFY2(dock && dock->isVisible() && !dock->visibleRegion().isEmpty(), id);
    }
    QTest::qWait(300);
    QVERIFY(testing::saveDocsImage(window_->grab().toImage(), QStringLiteral("three-tools.png")));
  }
};

int main(int argc, char** argv) {
  ToolsTogetherTest tests;
  return testing::runTests(tests, argc, argv);
}

#include "ToolsTogetherTest.moc"
