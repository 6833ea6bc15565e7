// The muscle editor tool in the host, on the shipped model, and the viewer's path
// point handle: choosing a muscle from the menus or the viewer, moving points by
// typing, by steps and by dragging the handle, attaching a point to the bone,
// adding and deleting points, segments, ranges and parameters, restoring. Lengths
// are checked against the geometry of the points (the engine's transforms), edits
// against the procedure log, and undo against the model as loaded.
#include <QAbstractButton>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QMouseEvent>
#include <QOpenGLWidget>
#include <QTableWidget>
#include <QUndoStack>
#include <cmath>

#include "GuiTestMain.h"
#include "ToolTestSupport.h"
#include "gui/logic/ActiveSession.h"
#include "gui/logic/DocumentSession.h"
#include "common/PluginRegistry.h"
#include "gui/widgets/MainWindow.h"
#include "reconsim/io/SegmentSurface.h"
#include "reconsim/model/MeshClosestPoint.h"
#include "reconsim/model/ModelCompare.h"
#include "reconsim/model/MusclePath.h"
#include "reconsim/model/Units.h"

using namespace reconsim;
using namespace reconsim::gui;
using namespace reconsim::gui::testing;

namespace {

const QString kModel = QStringLiteral(RECONSIM_TEST_MODEL);

// Millimetres as the user would type them, to the last digit.
QString millimetres(double metres) {
  return QString::number(metres * 1000.0, 'g', 17);
}

// The length of a path through the given root-frame points.
double pathLength(const std::vector<Eigen::Vector3d>& points) {
  double length = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
  return length;
}

}  // namespace

class MuscleEditorTest : public QObject {
  Q_OBJECT

 private:
  PluginRegistry plugins_;
  std::unique_ptr<MainWindow> window_;
  DocumentSession* document_ = nullptr;
  Model loaded_;

  QWidget* editor() const {
    QWidget* tool = window_->toolWidget(QStringLiteral("muscle_editor"));
    return tool ? tool->findChild<QWidget*>(QStringLiteral("muscleEditor")) : nullptr;
  }
  QWidget* viewer() const { return window_->toolWidget(QStringLiteral("viewer")); }
  QOpenGLWidget* view() const {
    return viewer()->findChild<QOpenGLWidget*>(QStringLiteral("view"));
  }
  template <typename T>
  T* child(const QString& name) const {
    T* w = editor()->findChild<T*>(name);
    if (!w) qWarning("no widget %s", qPrintable(name));
    return w;
  }
  QTableWidget* table() const { return child<QTableWidget>(QStringLiteral("pointTable")); }
  QAbstractButton* button(const QString& name) const { return child<QAbstractButton>(name); }
  QString message() const { return child<QLabel>(QStringLiteral("muscleMessage"))->text(); }
  const Model& model() const { return document_->model(); }
  int muscle(const char* name) const { return model().find_muscle(name); }
  double length(int m) const { return document_->state().muscles[m].muscle_tendon_length; }
  Eigen::Vector3d inRoot(int m, int k) const {
    return point_in_root(model().muscles[m].points[k], document_->state());
  }
  // Chooses a muscle as a user does: its group, then the muscle.
  void choose(const char* group, const char* name) {
    auto* groups = child<QComboBox>(QStringLiteral("groupCombo"));
    groups->setCurrentIndex(groups->findText(QString::fromLatin1(group)));
    auto* muscles = child<QComboBox>(QStringLiteral("muscleCombo"));
    muscles->setCurrentIndex(muscles->findText(QString::fromLatin1(name)));
  }
  void selectRow(int row) {
    const QRect cell = table()->visualRect(table()->model()->index(row, 0));
    QTest::mouseClick(table()->viewport(), Qt::LeftButton, Qt::NoModifier, cell.center());
  }
  QPointF onScreen(int m, int k) const {
    QPointF p;
    QMetaObject::invokeMethod(viewer(), "screenPosition", Q_RETURN_ARG(QPointF, p), Q_ARG(int, m),
                              Q_ARG(int, k));
    return p;
  }

 private slots:
  void init() {
    plugins_.discover(pluginSearchPath({}));
    QVERIFY2(plugins_.find(QStringLiteral("muscle_editor")), "the muscle editor plugin is missing");
    window_ = std::make_unique<MainWindow>(GuiOptions{}, plugins_);
    window_->setInteractive(false);
    document_ = window_->openModel(kModel);
    QVERIFY2(document_, qPrintable(window_->lastError()));
    loaded_ = document_->model();
    window_->resize(1500, 1000);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    QVERIFY(editor());
    QTest::qWait(100);
  }

  void cleanup() { window_.reset(); }

  void choosingFromMenusTableAndViewer() {
    // From the group menu.
    choose("knee_bend", "BIFEMSH");
    const int bifemsh = muscle("BIFEMSH");
    QCOMPARE(document_->selectedMuscle(), bifemsh);
    QCOMPARE(table()->rowCount(), 2);
    QCOMPARE(table()->item(0, 0)->text(), QStringLiteral("femur"));
    QCOMPARE(table()->item(1, 0)->text(), QStringLiteral("tibia"));
    QCOMPARE(table()->item(1, 1)->text().toDouble(), -10.1);  // mm
    // A row selected in the table is the session's selected point (the viewer's).
    selectRow(1);
    QCOMPARE(document_->selectedPathPoint(), 1);
    QVERIFY(child<QLineEdit>(QStringLiteral("point.x"))->isEnabled());
    QCOMPARE(child<QComboBox>(QStringLiteral("pointSegment"))->currentText(),
             QStringLiteral("tibia"));
    // Picked in the viewer: a click on SOL's first point shows SOL and that point.
    const int sol = muscle("SOL");
    const QPointF p = onScreen(sol, 0);
    QVERIFY(p.x() >= 0);
    QTest::mouseClick(view(), Qt::LeftButton, Qt::NoModifier, p.toPoint());
    QCOMPARE(document_->selectedMuscle(), sol);
    QCOMPARE(child<QComboBox>(QStringLiteral("muscleCombo"))->currentText(), QStringLiteral("SOL"));
    QCOMPARE(table()->currentRow(), document_->selectedPathPoint());
    // SOL is not a knee_bend muscle: the menu went to all muscles.
    QCOMPARE(child<QComboBox>(QStringLiteral("groupCombo"))->currentIndex(), 0);
    // The viewer's handle sits on the selected point.
    bool shown = false;
    QMetaObject::invokeMethod(viewer(), "handleShown", Q_RETURN_ARG(bool, shown));
    QVERIFY(shown);
  }

  void typedMoveAlongPathChangesLengthByDistance() {
    choose("knee_bend", "BIFEMSH");
    const int m = muscle("BIFEMSH");
    selectRow(1);
    const double before = length(m);
    // The tibia point moved 10 mm further along the line from the femur point:
    // a straight two-point path grows by exactly that.
    const int tibia = model().muscles[m].points[1].segment;
    const Eigen::Vector3d along = (inRoot(m, 1) - inRoot(m, 0)).normalized();
    const Eigen::Vector3d alongTibia =
        document_->state().segment_to_root[tibia].rotation.transpose() * along;
    const double d = 0.010;
    const Eigen::Vector3d target = model().muscles[m].points[1].position + d * alongTibia;
    for (int a = 0; a < 3; ++a) {
      type(child<QLineEdit>(QStringLiteral("point.%1").arg("xyz"[a])), millimetres(target[a]));
      QVERIFY2(message().isEmpty(), qPrintable(message()));
    }
    QCOMPARE(document_->undoStack()->count(), 3);  // one move per typed field
    QVERIFY((model().muscles[m].points[1].position - target).norm() < 1e-15);
    QVERIFY2(std::abs(length(m) - (before + d)) < 1e-12,
             qPrintable(QString::number(length(m) - before - d)));
    QVERIFY(document_->procedure().contains(QStringLiteral("m:move_point(\"BIFEMSH\", 2, {")));
    // The table shows the new numbers.
    QCOMPARE(table()->item(1, 1)->text(), QString::number(target.x() * 1000.0, 'f', 2));
    for (int i = 0; i < 3; ++i) document_->undoStack()->undo();
    QCOMPARE(length(m), before);
    QVERIFY2(compare_models(loaded_, model()).empty(), qPrintable(differences(loaded_, model())));
  }

  void stepButtonsMoveSelectedPoints() {
    choose("knee_bend", "BIFEMSH");
    const int m = muscle("BIFEMSH");
    const State& state = document_->state();
    const RigidTransform femur = state.segment_to_root[model().muscles[m].points[0].segment];
    const RigidTransform tibia = state.segment_to_root[model().muscles[m].points[1].segment];
    const Eigen::Vector3d p0 = inRoot(m, 0), p1 = inRoot(m, 1);
    const double before = length(m);
    child<QDoubleSpinBox>(QStringLiteral("stepSize"))->setValue(2.0);  // mm
    // One point, +x of its segment.
    selectRow(1);
    button(QStringLiteral("step.x+"))->click();
    const Eigen::Vector3d p1x = p1 + tibia.rotation * Eigen::Vector3d(0.002, 0, 0);
    QVERIFY(std::abs(length(m) - (p1x - p0).norm()) < 1e-12);
    // To first order the change is the step along the path's direction.
    const double firstOrder = 0.002 * (p1 - p0).normalized().dot(tibia.rotation.col(0));
    QVERIFY(std::abs((length(m) - before) - firstOrder) < 0.002 * 0.002 / (p1 - p0).norm());
    // Both points (shift-click the other row), -y each in its own segment.
    const QRect cell = table()->visualRect(table()->model()->index(0, 0));
    QTest::mouseClick(table()->viewport(), Qt::LeftButton, Qt::ShiftModifier, cell.center());
    QCOMPARE(table()->selectionModel()->selectedRows().size(), 2);
    button(QStringLiteral("step.y-"))->click();
    const Eigen::Vector3d p0y = p0 + femur.rotation * Eigen::Vector3d(0, -0.002, 0);
    const Eigen::Vector3d p1y = p1x + tibia.rotation * Eigen::Vector3d(0, -0.002, 0);
    QVERIFY(std::abs(length(m) - pathLength({p0y, p1y})) < 1e-12);
    QCOMPARE(document_->undoStack()->count(), 3);
    QVERIFY(document_->procedure().contains(QStringLiteral("m:move_point(\"BIFEMSH\", 1, {")));
    for (int i = 0; i < 3; ++i) document_->undoStack()->undo();
    QCOMPARE(length(m), before);
    QVERIFY2(compare_models(loaded_, model()).empty(), qPrintable(differences(loaded_, model())));
  }

  void attachPutsPointOnBoneSurface() {
    choose("ankle_pf", "SOL");
    const int m = muscle("SOL");
    selectRow(0);
    const PathPoint before = model().muscles[m].points[0];
    const std::vector<BoneMesh> bones =
        read_segment_bones(model(), before.segment,
                           bone_folders(document_->modelFolder().toStdString(), model().bone_path));
    QVERIFY(!bones.empty());
    const MeshClosestPoint surface(bones);
    const double distanceBefore = surface.closest(before.position).distance;
    QVERIFY2(distanceBefore > 1e-4, qPrintable(QString::number(distanceBefore)));
    button(QStringLiteral("attachToBone"))->click();
    QVERIFY2(message().isEmpty(), qPrintable(message()));
    QCOMPARE(document_->undoStack()->count(), 1);
    const Eigen::Vector3d on = model().muscles[m].points[0].position;
    QCOMPARE(model().muscles[m].points[0].segment, before.segment);
    QVERIFY2(surface.closest(on).distance < 1e-6,
             qPrintable(QString::number(surface.closest(on).distance)));
    // Brute force over every triangle agrees: nothing on the bone is nearer the old point.
    double nearest = std::numeric_limits<double>::infinity();
    for (int t = 0; t < surface.triangle_count(); ++t) {
      const auto& tri = surface.triangle(t);
      nearest = std::min(nearest, (closest_point_on_triangle(before.position, tri.a, tri.b, tri.c) -
                                   before.position)
                                      .norm());
    }
    QVERIFY(std::abs((on - before.position).norm() - nearest) < 1e-9);
    QVERIFY(document_->procedure().contains(QStringLiteral("m:move_point(\"SOL\", 1, {")));
    document_->undoStack()->undo();
    QVERIFY2(compare_models(loaded_, model()).empty(), qPrintable(differences(loaded_, model())));
  }

  void addingAndDeletingPoints() {
    choose("knee_bend", "BIFEMSH");
    const int m = muscle("BIFEMSH");
    const double before = length(m);
    const Eigen::Vector3d middle = 0.5 * (inRoot(m, 0) + inRoot(m, 1));
    selectRow(0);
    button(QStringLiteral("addPoint"))->click();
    QVERIFY2(message().isEmpty(), qPrintable(message()));
    QCOMPARE(table()->rowCount(), 3);
    // Halfway along the straight path, in the femur's frame: the length is the same.
    QVERIFY((inRoot(m, 1) - middle).norm() < 1e-12);
    QCOMPARE(table()->item(1, 0)->text(), QStringLiteral("femur"));
    QVERIFY(std::abs(length(m) - before) < 1e-12);
    QCOMPARE(document_->selectedPathPoint(), 1);
    QVERIFY(document_->procedure().contains(QStringLiteral("m:add_point(\"BIFEMSH\", 2,")));
    // Deleting it gives the muscle back.
    button(QStringLiteral("deletePoint"))->click();
    QCOMPARE(table()->rowCount(), 2);
    QVERIFY2(compare_models(loaded_, model()).empty(), qPrintable(differences(loaded_, model())));
    // A path keeps two points: the operation's error is shown.
    selectRow(0);
    button(QStringLiteral("deletePoint"))->click();
    QCOMPARE(table()->rowCount(), 2);
    QVERIFY2(message().contains(QStringLiteral("at least 2")), qPrintable(message()));
    QCOMPARE(document_->undoStack()->count(), 2);
  }

  // The shipped model has no wrap surfaces: the wrap table is empty, there is nothing
  // to add, and both buttons say what is missing without an edit.
  void wrapsOfAMuscleWithoutWrapObjects() {
    choose("knee_bend", "SEMIMEM");
    auto* wraps = child<QTableWidget>(QStringLiteral("wrapTable"));
    QVERIFY(wraps);
    QCOMPARE(wraps->rowCount(), 0);
    QCOMPARE(wraps->columnCount(), 4);
    QCOMPARE(child<QComboBox>(QStringLiteral("wrapObject"))->count(), 0);
    QCOMPARE(child<QComboBox>(QStringLiteral("wrapMethod"))->count(), 3);
    button(QStringLiteral("addWrap"))->click();
    QCOMPARE(message(), QStringLiteral("Choose a wrap object to add"));
    button(QStringLiteral("removeWrap"))->click();
    QCOMPARE(message(), QStringLiteral("Select a wrap to remove"));
    QCOMPARE(document_->undoStack()->count(), 0);
  }

  void segmentRangeParametersAndRestore() {
    choose("knee_ext", "RF");
    const int m = muscle("RF");
    selectRow(1);  // the femur via point, with a knee_angle range
    // Segment: a transfer of the point to the tibia (same numbers, new frame).
    auto* segments = child<QComboBox>(QStringLiteral("pointSegment"));
    const int tibia = model().find_segment("tibia");
    segments->setCurrentIndex(tibia);
    emit segments->activated(tibia);
    QCOMPARE(model().muscles[m].points[1].segment, tibia);
    QCOMPARE(model().muscles[m].points[1].position, loaded_.muscles[m].points[1].position);
    QVERIFY(document_->procedure().contains(
        QStringLiteral("m:set_point_segment(\"RF\", 2, \"tibia\")")));
    // Range in degrees.
    auto* coordinate = child<QComboBox>(QStringLiteral("rangeCoordinate"));
    coordinate->setCurrentIndex(coordinate->findText(QStringLiteral("knee_angle")));
    QVERIFY(!child<QLineEdit>(QStringLiteral("rangeMin"))->text().isEmpty());  // it has one
    child<QLineEdit>(QStringLiteral("rangeMin"))->setText(QStringLiteral("-120"));
    child<QLineEdit>(QStringLiteral("rangeMax"))->setText(QStringLiteral("-60"));
    button(QStringLiteral("setRange"))->click();
    QVERIFY2(message().isEmpty(), qPrintable(message()));
    const std::vector<CoordinateRange>& ranges = model().muscles[m].points[1].ranges;
    QCOMPARE(ranges.size(), std::size_t{1});
    QCOMPARE(ranges[0].min, degrees_to_radians(-120.0));
    QCOMPARE(ranges[0].max, degrees_to_radians(-60.0));
    // min above max: the operation's error.
    child<QLineEdit>(QStringLiteral("rangeMin"))->setText(QStringLiteral("10"));
    button(QStringLiteral("setRange"))->click();
    QVERIFY(!message().isEmpty());
    QCOMPARE(model().muscles[m].points[1].ranges[0].min, degrees_to_radians(-120.0));
    button(QStringLiteral("clearRange"))->click();
    QVERIFY(model().muscles[m].points[1].ranges.empty());
    QVERIFY(document_->procedure().contains(QStringLiteral("m:clear_point_range(\"RF\", 2")));
    // Parameters in the UI's units.
    type(child<QLineEdit>(QStringLiteral("param.max_force")), QStringLiteral("900"));
    type(child<QLineEdit>(QStringLiteral("param.optimal_fiber_length")), QStringLiteral("90"));
    type(child<QLineEdit>(QStringLiteral("param.tendon_slack_length")), QStringLiteral("350"));
    type(child<QLineEdit>(QStringLiteral("param.pennation_angle")), QStringLiteral("7"));
    type(child<QLineEdit>(QStringLiteral("param.activation")), QStringLiteral("0.5"));
    QVERIFY2(message().isEmpty(), qPrintable(message()));
    QCOMPARE(model().parameter(m, MuscleParameter::MaxForce), 900.0);
    QCOMPARE(model().parameter(m, MuscleParameter::OptimalFiberLength), 90.0 / 1000.0);
    QCOMPARE(model().parameter(m, MuscleParameter::TendonSlackLength), 350.0 / 1000.0);
    QCOMPARE(model().parameter(m, MuscleParameter::PennationAngle), degrees_to_radians(7.0));
    QCOMPARE(model().parameter(m, MuscleParameter::Activation), 0.5);
    // The force follows: at half activation and a new peak force.
    QVERIFY(document_->state().muscles[m].tendon_force != 0.0);
    type(child<QLineEdit>(QStringLiteral("param.activation")), QStringLiteral("2"));
    QVERIFY(!message().isEmpty());  // activation in [0, 1]
    QCOMPARE(model().parameter(m, MuscleParameter::Activation), 0.5);
    const int edits = document_->undoStack()->count();
    QCOMPARE(edits, 8);
    button(QStringLiteral("restoreMuscle"))->click();
    QCOMPARE(document_->undoStack()->count(), 9);
    QVERIFY2(compare_models(loaded_, model()).empty(), qPrintable(differences(loaded_, model())));
    QVERIFY(document_->procedure().contains(QStringLiteral("m:restore_muscle(\"RF\")")));
    QCOMPARE(child<QLineEdit>(QStringLiteral("param.max_force"))->text(), QStringLiteral("779"));
  }

  void handleDragInViewerAppliesOneMove() {
    const int m = muscle("BIFEMSH");
    document_->setSelection(m, 1);
    bool shown = false;
    QMetaObject::invokeMethod(viewer(), "handleShown", Q_RETURN_ARG(bool, shown));
    QVERIFY(shown);
    QPointF at;
    QMetaObject::invokeMethod(viewer(), "handleScreenPosition", Q_RETURN_ARG(QPointF, at));
    QVERIFY((at - onScreen(m, 1)).manhattanLength() < 1.0);
    const Eigen::Vector3d before = inRoot(m, 1);
    const double lengthBefore = length(m);
    const QPoint from = at.toPoint();
    const QPoint to = from + QPoint(40, -25);
    QVERIFY(view()->rect().contains(to));
    QTest::mousePress(view(), Qt::LeftButton, Qt::NoModifier, from);
    for (int s = 1; s <= 5; ++s) {
      const QPoint p = from + (to - from) * s / 5;
      QMouseEvent move(QEvent::MouseMove, p, view()->mapToGlobal(p), Qt::NoButton, Qt::LeftButton,
                       Qt::NoModifier);
      QApplication::sendEvent(view(), &move);
    }
    QCOMPARE(document_->undoStack()->count(), 0);  // a preview only
    QTest::mouseRelease(view(), Qt::LeftButton, Qt::NoModifier, to);
    QCOMPARE(document_->undoStack()->count(), 1);
    QVERIFY2(document_->procedure().contains(QStringLiteral("m:move_point(\"BIFEMSH\", 2, {")),
             qPrintable(document_->procedure()));
    // The point is drawn where it was let go, in its own segment, and the path changed.
    QCOMPARE(model().muscles[m].points[1].segment, loaded_.muscles[m].points[1].segment);
    const QPointF now = onScreen(m, 1);
    QVERIFY2((now - QPointF(to)).manhattanLength() < 3.0,
             qPrintable(QStringLiteral("%1,%2").arg(now.x()).arg(now.y())));
    QVERIFY((inRoot(m, 1) - before).norm() > 1e-3);
    QVERIFY(std::abs(length(m) - pathLength({inRoot(m, 0), inRoot(m, 1)})) < 1e-12);
    QVERIFY(length(m) != lengthBefore);
    // Undone: the model as loaded, and the handle back where the drag began.
    document_->undoStack()->undo();
    QVERIFY2(compare_models(loaded_, model()).empty(), qPrintable(differences(loaded_, model())));
    QMetaObject::invokeMethod(viewer(), "handleScreenPosition", Q_RETURN_ARG(QPointF, at));
    QVERIFY((at - QPointF(from)).manhattanLength() < 1.5);
  }
};

int main(int argc, char** argv) {
  MuscleEditorTest tests;
  return testing::runTests(tests, argc, argv);
}

#include "MuscleEditorTest.moc"
