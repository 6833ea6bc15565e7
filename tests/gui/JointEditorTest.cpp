// The joint editor tool in the host, on the shipped model: dragging a knot of the
// knee's spline with the mouse, typing constants and axes, adding and deleting
// knots, reverting the joint. Each edit is checked against the engine (a copy of
// the model edited directly and evaluated), undone back to the exact model, and
// found in the procedure log.
#include <QAbstractButton>
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QMouseEvent>
#include <QUndoStack>
#include <cmath>

#include "GuiTestMain.h"
#include "ToolTestSupport.h"
#include "gui/logic/ActiveSession.h"
#include "gui/logic/DocumentSession.h"
#include "common/PluginRegistry.h"
#include "gui/widgets/MainWindow.h"
#include "reconsim/model/Evaluation.h"
#include "reconsim/model/ModelCompare.h"
#include "reconsim/model/Units.h"

using namespace reconsim;
using namespace reconsim::gui;
using namespace reconsim::gui::testing;

namespace {

const QString kModel = QStringLiteral(RECONSIM_TEST_MODEL);

// Press on `from`, move in a few steps to `to`, release there.
void drag(QWidget* widget, const QPoint& from, const QPoint& to) {
  QTest::mousePress(widget, Qt::LeftButton, Qt::NoModifier, from);
  for (int i = 1; i <= 4; ++i) dragTo(widget, from + (to - from) * i / 4);
  QTest::mouseRelease(widget, Qt::LeftButton, Qt::NoModifier, to);
}

}  // namespace

class JointEditorTest : public QObject {
  Q_OBJECT

 private:
  PluginRegistry plugins_;
  std::unique_ptr<MainWindow> window_;
  DocumentSession* document_ = nullptr;
  Model loaded_;

  QWidget* editor() const {
    QWidget* tool = window_->toolWidget(QStringLiteral("joint_editor"));
    return tool ? tool->findChild<QWidget*>(QStringLiteral("jointEditor")) : nullptr;
  }
  template <typename T>
  T* child(const QString& name) const {
    T* w = editor()->findChild<T*>(name);
    if (!w) qWarning("no widget %s", qPrintable(name));
    return w;
  }
  QWidget* spline() const { return child<QWidget>(QStringLiteral("splineView")); }
  QPointF knotPixel(int index) const {
    QPointF p;
    QMetaObject::invokeMethod(spline(), "pointPosition", Q_RETURN_ARG(QPointF, p),
                              Q_ARG(int, index));
    return p;
  }
  int knotCount() const {
    int n = 0;
    QMetaObject::invokeMethod(spline(), "pointCount", Q_RETURN_ARG(int, n));
    return n;
  }
  QString shownFunction() const {
    QString name;
    QMetaObject::invokeMethod(editor(), "shownFunction", Q_RETURN_ARG(QString, name));
    return name;
  }
  const Model& model() const { return document_->model(); }
  int knee() const { return model().find_joint("knee"); }
  int tibia() const { return model().find_segment("tibia"); }
  // The knee's tx function (f5 in the shipped model), as the model names it.
  int kneeTxFunction() const { return model().joints[knee()].dofs[kTx].terms[0].function; }
  QString message() const { return child<QLabel>(QStringLiteral("jointMessage"))->text(); }

 private slots:
  void init() {
    plugins_.discover(pluginSearchPath({}));
    QVERIFY2(plugins_.find(QStringLiteral("joint_editor")), "the joint editor plugin is missing");
    window_ = std::make_unique<MainWindow>(GuiOptions{}, plugins_);
    window_->setInteractive(false);
    document_ = window_->openModel(kModel);
    QVERIFY2(document_, qPrintable(window_->lastError()));
    loaded_ = document_->model();
    window_->resize(1400, 1000);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    QVERIFY(editor());
    auto* joints = child<QComboBox>(QStringLiteral("jointCombo"));
    QVERIFY(joints);
    joints->setCurrentIndex(joints->findText(QStringLiteral("knee")));
    QCOMPARE(joints->currentText(), QStringLiteral("knee"));
    // Make the curve big enough to aim at.
    window_->findChild<QWidget*>(QStringLiteral("tool.joint_editor"))->raise();
    spline()->setMinimumSize(360, 260);
    QTest::qWait(100);
  }

  void cleanup() { window_.reset(); }

  void showsKneeDofsAndAxes() {
    // Order, axes and the six dofs as the model has them.
    QVERIFY(
        child<QLabel>(QStringLiteral("jointInfo"))->text().contains(QStringLiteral("t r3 r1 r2")));
    const Joint& j = model().joints[knee()];
    for (int a = 0; a < 3; ++a) {
      for (int k = 0; k < 3; ++k) {
        auto* e = child<QLineEdit>(QStringLiteral("axis%1.%2").arg(a + 1).arg("xyz"[k]));
        QVERIFY(e);
        QCOMPARE(e->text().toDouble(), j.axes[a][k]);
      }
    }
    // tx, ty and r3 are functions of knee_angle; tz, r1, r2 constants.
    for (int d = 0; d < kDofCount; ++d) {
      const bool function = j.dofs[d].terms[0].kind == DofTerm::Kind::Function;
      const QString id = QStringLiteral("%1.0").arg(dof_name(d));
      QCOMPARE(editor()->findChild<QAbstractButton*>(QStringLiteral("function.") + id) != nullptr,
               function);
      QCOMPARE(editor()->findChild<QLineEdit*>(QStringLiteral("constant.") + id) != nullptr,
               !function);
    }
    // The first function term is shown; its knots are drawn inside the view.
    QCOMPARE(shownFunction(), QString::fromStdString(model().functions[kneeTxFunction()].name));
    QCOMPARE(knotCount(), static_cast<int>(model().functions[kneeTxFunction()].curve.size()));
    for (int i = 0; i < knotCount(); ++i)
      QVERIFY(spline()->rect().contains(knotPixel(i).toPoint()));
    // Another function term: the r3 spline.
    child<QAbstractButton>(QStringLiteral("function.r3.0"))->click();
    const int r3 = j.dofs[kR3].terms[0].function;
    QCOMPARE(shownFunction(), QString::fromStdString(model().functions[r3].name));
  }

  void draggingKneeKnotChangesTibiaAndMomentArm() {
    const int f = kneeTxFunction();
    const ScalarFunction before = model().functions[f].curve;
    const int i = static_cast<int>(before.size()) / 2;
    // Pose the knee at that knot, where the change is largest.
    const int q = model().find_coordinate("knee_angle");
    document_->setCoordinate(q, before.x()[i]);
    const int muscle = model().find_muscle("BIFEMSH");
    const double armBefore = document_->state().moment_arm(muscle, q);
    const RigidTransform tibiaBefore = document_->state().segment_to_root[tibia()];

    const QPoint from = knotPixel(i).toPoint();
    const QPoint to = from + QPoint(0, -40);  // up: tx grows
    QTest::mousePress(spline(), Qt::LeftButton, Qt::NoModifier, from);
    for (int s = 1; s <= 4; ++s) dragTo(spline(), from + (to - from) * s / 4);
    // During the drag only the preview moves: no edit yet.
    QCOMPARE(document_->undoStack()->count(), 0);
    QCOMPARE(model().functions[f].curve, before);
    QTest::mouseRelease(spline(), Qt::LeftButton, Qt::NoModifier, to);
    QCOMPARE(document_->undoStack()->count(), 1);
    QVERIFY2(message().isEmpty(), qPrintable(message()));

    // One knot moved, upward, its x between its neighbours; the rest as they were.
    const ScalarFunction& after = model().functions[f].curve;
    QCOMPARE(after.size(), before.size());
    QVERIFY(after.y()[i] > before.y()[i] + 1e-4);
    for (std::size_t k = 0; k < after.size(); ++k) {
      if (static_cast<int>(k) == i) continue;
      QCOMPARE(after.x()[k], before.x()[k]);
      QCOMPARE(after.y()[k], before.y()[k]);
    }
    // The session's state is the engine's for the model with exactly that knot.
    Model expected = loaded_;
    expected.functions[f].curve.set_point(i, after.x()[i], after.y()[i]);
    QVERIFY2(compare_models(expected, model()).empty(), qPrintable(differences(expected, model())));
    State state(expected);
    state.q = document_->state().q;
    evaluate_pose(expected, state);
    const RigidTransform& tibiaAfter = document_->state().segment_to_root[tibia()];
    QVERIFY((tibiaAfter.translation - tibiaBefore.translation).norm() > 1e-4);
    QVERIFY((tibiaAfter.translation - state.segment_to_root[tibia()].translation).norm() < 1e-12);
    const double armAfter = document_->state().moment_arm(muscle, q);
    QVERIFY2(std::abs(armAfter - armBefore) > 1e-6,
             qPrintable(QStringLiteral("%1 %2").arg(armBefore).arg(armAfter)));
    QVERIFY(std::abs(armAfter - state.moment_arm(muscle, q)) < 1e-12);

    // In the procedure log, as the operation's Lua line.
    const std::string line = to_lua(
        model(), MoveFunctionPoint{model().functions[f].name, i, after.x()[i], after.y()[i]});
    QVERIFY2(document_->procedure().contains(QString::fromStdString(line)),
             qPrintable(document_->procedure()));

    // Undo gives back the exact model and pose.
    document_->undoStack()->undo();
    QVERIFY2(compare_models(loaded_, model()).empty(), qPrintable(differences(loaded_, model())));
    QCOMPARE(document_->state().segment_to_root[tibia()].translation, tibiaBefore.translation);
    QCOMPARE(document_->state().moment_arm(muscle, q), armBefore);
    // The view shows the model again: knot i back at its pixel.
    QVERIFY((knotPixel(i) - QPointF(from)).manhattanLength() < 1.0);
  }

  void knotCannotPassItsNeighbour() {
    const int f = kneeTxFunction();
    const ScalarFunction before = model().functions[f].curve;
    // Knot 1 dragged to the right of knot 2: x would not increase.
    const QPoint from = knotPixel(1).toPoint();
    const QPoint to = knotPixel(2).toPoint() + QPoint(15, 0);
    drag(spline(), from, to);
    QCOMPARE(document_->undoStack()->count(), 0);
    QCOMPARE(model().functions[f].curve, before);
    QVERIFY2(message().contains(QStringLiteral("increas")), qPrintable(message()));
  }

  void addingAndDeletingKnots() {
    const int f = kneeTxFunction();
    const ScalarFunction before = model().functions[f].curve;
    const int n = static_cast<int>(before.size());
    // A double-click between knots 1 and 2, off the curve: a new knot there.
    const QPointF a = knotPixel(1), b = knotPixel(2);
    const QPoint at = ((a + b) / 2).toPoint() + QPoint(0, -25);
    QTest::mouseDClick(spline(), Qt::LeftButton, Qt::NoModifier, at);
    QCOMPARE(document_->undoStack()->count(), 1);
    QCOMPARE(knotCount(), n + 1);
    const ScalarFunction& added = model().functions[f].curve;
    QCOMPARE(static_cast<int>(added.size()), n + 1);
    QVERIFY(added.x()[2] > before.x()[1] && added.x()[2] < before.x()[2]);
    QVERIFY(document_->procedure().contains(QStringLiteral("m:add_function_point(")));
    // Select it with a click and press Delete: the function is as loaded again.
    QTest::mouseClick(spline(), Qt::LeftButton, Qt::NoModifier, knotPixel(2).toPoint());
    QTest::keyClick(spline(), Qt::Key_Delete);
    QCOMPARE(document_->undoStack()->count(), 2);
    QCOMPARE(model().functions[f].curve, before);
    QVERIFY(document_->procedure().contains(QStringLiteral("m:delete_function_point(")));
    // A function keeps at least 2 knots, whatever the user deletes: an error, shown.
    for (int k = n - 1; k >= 0; --k) {
      QTest::mouseClick(spline(), Qt::LeftButton, Qt::NoModifier, knotPixel(0).toPoint());
      QTest::keyClick(spline(), Qt::Key_Delete);
    }
    QCOMPARE(knotCount(), 2);
    QVERIFY2(message().contains(QStringLiteral("2")), qPrintable(message()));
    QCOMPARE(document_->undoStack()->count(), 2 + n - 2);
  }

  void typedConstantIsUndoable() {
    auto* tz = child<QLineEdit>(QStringLiteral("constant.tz.0"));
    QVERIFY(tz);
    const RigidTransform tibiaBefore = document_->state().segment_to_root[tibia()];
    type(tz, QStringLiteral("5"));  // millimetres
    QVERIFY2(message().isEmpty(), qPrintable(message()));
    QCOMPARE(document_->undoStack()->count(), 1);
    QCOMPARE(model().joints[knee()].dofs[kTz].terms[0].constant, 0.005);
    // tz comes first in the knee's order: the tibia moves 5 mm along the femur's z.
    const RigidTransform femur = document_->state().segment_to_root[model().find_segment("femur")];
    const Eigen::Vector3d moved =
        document_->state().segment_to_root[tibia()].translation - tibiaBefore.translation;
    QVERIFY((moved - femur.rotation * Eigen::Vector3d(0, 0, 0.005)).norm() < 1e-12);
    QVERIFY(
        document_->procedure().contains(QStringLiteral("m:set_joint_constant(\"knee\", \"tz\"")));
    // A rotation constant is typed in degrees.
    auto* r1 = child<QLineEdit>(QStringLiteral("constant.r1.0"));
    type(r1, QStringLiteral("2.5"));
    QCOMPARE(model().joints[knee()].dofs[kR1].terms[0].constant, degrees_to_radians(2.5));
    // Not a number: an error, no edit, the field shows the model again.
    type(tz, QStringLiteral("abc"));
    QCOMPARE(document_->undoStack()->count(), 2);
    QVERIFY(!message().isEmpty());
    QCOMPARE(tz->text(), QStringLiteral("5"));
    document_->undoStack()->undo();
    document_->undoStack()->undo();
    QVERIFY2(compare_models(loaded_, model()).empty(), qPrintable(differences(loaded_, model())));
    QCOMPARE(tz->text().toDouble(), 0.0);
  }

  void typedAxisStaysUnitAndIsUndoable() {
    auto* x = child<QLineEdit>(QStringLiteral("axis3.x"));
    QVERIFY(x);
    type(x, QStringLiteral("0.1"));
    QVERIFY2(message().isEmpty(), qPrintable(message()));
    QCOMPARE(document_->undoStack()->count(), 1);
    const Eigen::Vector3d axis = model().joints[knee()].axes[2];
    QVERIFY((axis - Eigen::Vector3d(0.1, 0.0, 1.0).normalized()).norm() < 1e-15);
    QVERIFY(std::abs(axis.norm() - 1.0) < 1e-15);
    // The fields show the stored unit axis.
    QVERIFY(std::abs(child<QLineEdit>(QStringLiteral("axis3.z"))->text().toDouble() - axis.z()) <
            1e-9);
    QVERIFY(document_->procedure().contains(QStringLiteral("m:set_joint_axis(\"knee\", \"r3\"")));
    // A zero axis ((1, 0, 0) with x set to 0) is refused with the operation's message.
    auto* axis1x = child<QLineEdit>(QStringLiteral("axis1.x"));
    type(axis1x, QStringLiteral("0"));
    QCOMPARE(document_->undoStack()->count(), 1);
    QVERIFY2(message().contains(QStringLiteral("zero")), qPrintable(message()));
    QCOMPARE(axis1x->text().toDouble(), 1.0);
    document_->undoStack()->undo();
    QVERIFY2(compare_models(loaded_, model()).empty(), qPrintable(differences(loaded_, model())));
  }

  void revertRestoresJoint() {
    type(child<QLineEdit>(QStringLiteral("constant.tz.0")), QStringLiteral("3"));
    type(child<QLineEdit>(QStringLiteral("axis3.x")), QStringLiteral("0.2"));
    const int i = knotCount() / 2;
    const QPoint from = knotPixel(i).toPoint();
    drag(spline(), from, from + QPoint(0, 30));
    QCOMPARE(document_->undoStack()->count(), 3);
    QVERIFY(compare_models(loaded_, model()).size() >= 3);
    child<QAbstractButton>(QStringLiteral("revertJoint"))->click();
    QCOMPARE(document_->undoStack()->count(), 4);
    QVERIFY2(compare_models(loaded_, model()).empty(), qPrintable(differences(loaded_, model())));
    QVERIFY(document_->procedure().contains(QStringLiteral("m:restore_joint(\"knee\")")));
    // The editor shows the joint as loaded.
    QCOMPARE(child<QLineEdit>(QStringLiteral("constant.tz.0"))->text().toDouble(), 0.0);
    QVERIFY((knotPixel(i) - QPointF(from)).manhattanLength() < 1.0);
    // The revert is an edit too: undo gives back the edited joint.
    document_->undoStack()->undo();
    QCOMPARE(model().joints[knee()].dofs[kTz].terms[0].constant, 0.003);
  }
};

int main(int argc, char** argv) {
  JointEditorTest tests;
  return testing::runTests(tests, argc, argv);
}

#include "JointEditorTest.moc"
