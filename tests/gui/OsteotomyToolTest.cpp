// The osteotomy tool in the host, on the shipped model: a plane typed across the
// femoral shaft and a 20 degree derotation about the shaft axis, applied with the
// button. The knee (the tibia's place) and the muscles' lengths in the session are
// checked against the engine on a copy of the model with the same Osteotomy applied
// directly, the live panel's before and after against the engine too, and undo must
// give back the exact model and pose. A plane that does not separate the hip from the
// knee is refused with the operation's message and changes nothing. The 3D view: its
// plane widget and the moving fragment's box, dragged (through their representations
// and events, and the plane with the mouse too), type the plane and the repositioning
// into the fields, which place the moving fragment's actor.
#include <Eigen/Geometry>
#include <QAbstractButton>
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QUndoStack>
#include <cmath>
#include <tuple>
#include <utility>

#include "GuiTestMain.h"
#include "ToolTestSupport.h"
#include "gui/logic/DocumentSession.h"
#include "common/PluginRegistry.h"
#include "gui/widgets/MainWindow.h"
#include "reconsim/render/OsteotomyBones.h"
#include "reconsim/model/Evaluation.h"
#include "reconsim/model/Kinematics.h"
#include "reconsim/model/ModelCompare.h"
#include "reconsim/model/Units.h"
#include "reconsim/surgery/Operation.h"

using namespace reconsim;
using namespace reconsim::gui;
using namespace reconsim::gui::testing;

namespace {

const QString kModel = QStringLiteral(RECONSIM_TEST_MODEL);

double matrixDistance(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return (a - b).cwiseAbs().maxCoeff();
}

// The cut of the derotation: across the shaft 25 cm below the femur's origin (the hip
// center), between the proximal origin of the short head of biceps femoris (y = -0.211)
// and the gastrocnemius heads (y about -0.39), so those move and BIFEMSH crosses the cut.
Osteotomy femoralDerotation() {
  Osteotomy op;
  op.segment = "femur";
  op.point = Eigen::Vector3d(0.0, -250.0 / 1000.0, 0.0);
  op.normal = Eigen::Vector3d(0.0, 1.0, 0.0);
  op.moving = Osteotomy::Moving::Distal;
  op.axis = Eigen::Vector3d(0.0, 1.0, 0.0);
  op.angle = degrees_to_radians(20.0);
  op.pivot = op.point;
  return op;
}

// x' = R (x - pivot) + pivot + t, as the operation's joint puts the moving side.
Eigen::Isometry3d repositioning(const Osteotomy& op) {
  Eigen::Isometry3d moved = Eigen::Isometry3d::Identity();
  moved.linear() = Eigen::AngleAxisd(op.angle, op.axis.normalized()).toRotationMatrix();
  moved.translation() = op.pivot - moved.linear() * op.pivot + op.translation;
  return moved;
}

QVariantList list(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

QVariantList rowByRow(const Eigen::Isometry3d& t) {
  QVariantList numbers;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) numbers << t.matrix()(r, c);
  }
  return numbers;
}

// 16 numbers row by row as a transform (identity when there are not 16).
Eigen::Isometry3d fromRows(const std::vector<double>& numbers) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  if (numbers.size() != 16) return t;
  for (int k = 0; k < 16; ++k) t.matrix()(k / 4, k % 4) = numbers[k];
  return t;
}

double transformDistance(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff();
}

}  // namespace

class OsteotomyToolTest : public QObject {
  Q_OBJECT

 private:
  PluginRegistry plugins_;
  std::unique_ptr<MainWindow> window_;
  DocumentSession* document_ = nullptr;
  Model loaded_;

  QWidget* tool() const {
    QWidget* w = window_->toolWidget(QStringLiteral("osteotomy"));
    return w ? w->findChild<QWidget*>(QStringLiteral("osteotomyTool")) : nullptr;
  }
  template <typename T>
  T* child(const QString& name) const {
    T* w = tool()->findChild<T*>(name);
    if (!w) qWarning("no widget %s", qPrintable(name));
    return w;
  }
  void typeTriple(const QString& prefix, double x, double y, double z) {
    const double v[3] = {x, y, z};
    for (int k = 0; k < 3; ++k) {
      type(child<QLineEdit>(prefix + QStringLiteral(".") + "xyz"[k]), QString::number(v[k]));
    }
  }
  double panel(const char* method) const {
    double value = 0.0;
    QMetaObject::invokeMethod(tool(), method, Q_RETURN_ARG(double, value));
    return value;
  }
  double lengthChange(const QString& muscle) const {
    double value = 0.0;
    QMetaObject::invokeMethod(tool(), "lengthChange", Q_RETURN_ARG(double, value),
                              Q_ARG(QString, muscle));
    return value;
  }
  void chooseSegment(const QString& name) {
    auto* segments = child<QComboBox>(QStringLiteral("osteotomySegment"));
    segments->setCurrentIndex(segments->findText(name));
    QCOMPARE(segments->currentText(), name);
  }
  QString plan() const { return child<QLabel>(QStringLiteral("osteotomyPlan"))->text(); }
  QString message() const { return child<QLabel>(QStringLiteral("osteotomyMessage"))->text(); }
  const Model& model() const { return document_->model(); }
  QWidget* view3d() const { return child<QWidget>(QStringLiteral("osteotomyView3D")); }
  Eigen::Vector3d typedTriple(const QString& prefix, double scale) const {
    Eigen::Vector3d v;
    for (int k = 0; k < 3; ++k) {
      v[k] = child<QLineEdit>(prefix + QStringLiteral(".") + "xyz"[k])->text().toDouble() / scale;
    }
    return v;
  }
  // The fields as the operation they describe (what Apply applies).
  Osteotomy typed() const {
    Osteotomy op;
    op.segment = child<QComboBox>(QStringLiteral("osteotomySegment"))->currentText().toStdString();
    op.moving = child<QComboBox>(QStringLiteral("movingSide"))->currentIndex() == 0
                    ? Osteotomy::Moving::Distal
                    : Osteotomy::Moving::Proximal;
    op.point = typedTriple(QStringLiteral("plane.point"), 1000.0);
    op.normal = typedTriple(QStringLiteral("plane.normal"), 1.0);
    op.translation = typedTriple(QStringLiteral("translate"), 1000.0);
    op.axis = typedTriple(QStringLiteral("rotate.axis"), 1.0);
    op.angle = degrees_to_radians(
        child<QLineEdit>(QStringLiteral("rotate.angle"))->text().toDouble());
    op.pivot = typedTriple(QStringLiteral("rotate.pivot"), 1000.0);
    return op;
  }
  std::vector<double> viewNumbers(const char* method) const {
    QVariantList value;
    QMetaObject::invokeMethod(view3d(), method, Q_RETURN_ARG(QVariantList, value));
    return toVector(value);
  }
  int fragmentPolygons(bool moving) const {
    int value = -1;
    QMetaObject::invokeMethod(view3d(), "fragmentPolygons", Q_RETURN_ARG(int, value),
                              Q_ARG(bool, moving));
    return value;
  }
  bool dragPlane(const Eigen::Vector3d& origin, const Eigen::Vector3d& normal) {
    bool done = false;
    QMetaObject::invokeMethod(view3d(), "dragPlane", Q_RETURN_ARG(bool, done),
                              Q_ARG(QVariantList, list(origin)), Q_ARG(QVariantList, list(normal)));
    return done;
  }
  bool dragFragment(const Eigen::Isometry3d& moved) {
    bool done = false;
    QMetaObject::invokeMethod(view3d(), "dragFragment", Q_RETURN_ARG(bool, done),
                              Q_ARG(QVariantList, rowByRow(moved)));
    return done;
  }
  // The plane widget's origin and unit normal.
  std::pair<Eigen::Vector3d, Eigen::Vector3d> widgetPlane() const {
    const std::vector<double> v = viewNumbers("widgetPlane");
    return {Eigen::Vector3d(v[0], v[1], v[2]), Eigen::Vector3d(v[3], v[4], v[5])};
  }
  // The muscles of the live panel's group.
  std::vector<int> groupMuscles() const {
    const int g = model().find_group(
        child<QComboBox>(QStringLiteral("effectGroup"))->currentText().toStdString());
    if (g >= 0) return model().groups[g].muscles;
    std::vector<int> all(model().muscles.size());
    for (std::size_t m = 0; m < all.size(); ++m) all[m] = static_cast<int>(m);
    return all;
  }
  // The engine's moment of the panel's group about `coordinate` on a copy of the model
  // cut by `op`, at the session's pose.
  double momentAfter(const Osteotomy& op, int coordinate) const {
    Model cut = model();
    apply_operation(cut, model(), op, render::cut_segment_bones);
    State engine(cut);
    engine.q = document_->state().q;
    evaluate_pose(cut, engine);
    return total_moment(engine, groupMuscles(), coordinate);
  }
  // The femur's path points on the side of the plane the normal points to.
  int pathPointsAbove(const Eigen::Vector3d& point, const Eigen::Vector3d& normal) const {
    int above = 0;
    for (const Muscle& m : model().muscles) {
      for (const PathPoint& p : m.points) {
        if (p.segment == segment("femur") && normal.dot(p.position - point) > 0) ++above;
      }
    }
    return above;
  }
  int segment(const char* name) const { return model().find_segment(name); }
  double length(const State& state, const char* muscle) const {
    return state.muscles[model().find_muscle(muscle)].muscle_tendon_length;
  }

 private slots:
  void init() {
    plugins_.discover(pluginSearchPath({}));
    QVERIFY2(plugins_.find(QStringLiteral("osteotomy")), "the osteotomy plugin is missing");
    window_ = std::make_unique<MainWindow>(GuiOptions{}, plugins_);
    window_->setInteractive(false);
    document_ = window_->openModel(kModel);
    QVERIFY2(document_, qPrintable(window_->lastError()));
    loaded_ = document_->model();
    window_->resize(1400, 1000);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    QVERIFY(tool());
    window_->findChild<QWidget*>(QStringLiteral("tool.osteotomy"))->raise();
    QTest::qWait(50);
  }

  void cleanup() { window_.reset(); }

  void defaultPlaneCrossesFemurAndShowsWhatMoves() {
    chooseSegment(QStringLiteral("femur"));
    // Halfway between the hip (the femur's origin) and the knee at the default pose,
    // normal from hip to knee.
    const State defaults(model());
    const int knee = model().find_joint("knee");
    const Eigen::Vector3d kneeOrigin =
        joint_transform(model(), model().joints[knee], defaults).translation;
    for (int k = 0; k < 3; ++k) {
      const QString axis(QChar("xyz"[k]));
      const double point = child<QLineEdit>("plane.point." + axis)->text().toDouble();
      const double normal = child<QLineEdit>("plane.normal." + axis)->text().toDouble();
      QVERIFY(std::abs(point / 1000.0 - kneeOrigin[k] / 2) < 1e-9);
      QVERIFY(std::abs(normal - kneeOrigin.normalized()[k]) < 1e-9);
    }
    // The knee moves (the hip does not), with the femur's path points below the middle.
    int below = 0;
    for (const Muscle& m : model().muscles) {
      for (const PathPoint& p : m.points) {
        if (p.segment == segment("femur") && kneeOrigin.dot(p.position - kneeOrigin / 2) > 0)
          ++below;
      }
    }
    QVERIFY(below > 5);
    QVERIFY2(plan().contains(QStringLiteral("joints knee;")), qPrintable(plan()));
    QVERIFY2(plan().contains(QStringLiteral("%1 path points").arg(below)), qPrintable(plan()));
    int marks = 0;
    QMetaObject::invokeMethod(child<QWidget>(QStringLiteral("osteotomyPreview")), "movingMarkCount",
                              Q_RETURN_ARG(int, marks));
    QCOMPARE(marks, below + 1);  // the points and the knee
    // The panel follows the pose: the group's moment at the new pose, as the engine has it.
    const int group = model().find_group(
        child<QComboBox>(QStringLiteral("effectGroup"))->currentText().toStdString());
    const int coordinate = child<QComboBox>(QStringLiteral("effectCoordinate"))->currentIndex();
    QVERIFY(group >= 0 && coordinate >= 0);
    const double atDefault = panel("momentBefore");
    document_->setCoordinate(coordinate, document_->state().q[coordinate] + 0.2);
    const double moved =
        total_moment(document_->state(), model().groups[group].muscles, coordinate);
    QVERIFY(std::abs(panel("momentBefore") - moved) < 1e-12);
    QVERIFY2(std::abs(moved - atDefault) > 1e-3,
             qPrintable(QStringLiteral("%1 %2").arg(atDefault).arg(moved)));
    // Proximal: the hip moves instead, with the other points.
    auto* moving = child<QComboBox>(QStringLiteral("movingSide"));
    moving->setCurrentIndex(1);
    QVERIFY2(plan().contains(QStringLiteral("joints hip;")), qPrintable(plan()));
    QCOMPARE(document_->undoStack()->count(), 0);  // looking is not an edit
  }

  void femoralDerotationMovesKneeAndMuscles() {
    // A knee flexed to 30 degrees, so that the knee flexors have a moment.
    const int kneeAngle = model().find_coordinate("knee_angle");
    document_->setCoordinate(kneeAngle, degrees_to_radians(-30.0));
    chooseSegment(QStringLiteral("femur"));
    typeTriple(QStringLiteral("plane.point"), 0, -250, 0);
    typeTriple(QStringLiteral("plane.normal"), 0, 1, 0);
    typeTriple(QStringLiteral("translate"), 0, 0, 0);
    typeTriple(QStringLiteral("rotate.axis"), 0, 1, 0);
    type(child<QLineEdit>(QStringLiteral("rotate.angle")), QStringLiteral("20"));
    typeTriple(QStringLiteral("rotate.pivot"), 0, -250, 0);
    auto* groups = child<QComboBox>(QStringLiteral("effectGroup"));
    groups->setCurrentIndex(groups->findText(QStringLiteral("knee_bend")));
    // The group's coordinate is chosen with it.
    QCOMPARE(child<QComboBox>(QStringLiteral("effectCoordinate"))->currentText(),
             QStringLiteral("knee_angle"));
    QVERIFY2(plan().contains(QStringLiteral("joints knee;")), qPrintable(plan()));

    // The engine on a copy with the same operation, at the same pose.
    const Osteotomy op = femoralDerotation();
    Model expected = loaded_;
    apply_operation(expected, loaded_, op, render::cut_segment_bones);  // as the host cuts
    State engine(expected);
    engine.q = document_->state().q;
    evaluate_pose(expected, engine);
    const State before = document_->state();
    const std::vector<int>& kneeBend = model().groups[model().find_group("knee_bend")].muscles;

    // The live panel, before applying: the engine's numbers.
    QVERIFY(std::abs(panel("momentBefore") - total_moment(before, kneeBend, kneeAngle)) < 1e-12);
    QVERIFY(std::abs(panel("momentAfter") - total_moment(engine, kneeBend, kneeAngle)) < 1e-12);
    QVERIFY(std::abs(panel("momentAfter") - panel("momentBefore")) > 1e-3);
    const double crossingChange = length(engine, "BIFEMSH") - length(before, "BIFEMSH");
    QVERIFY2(std::abs(crossingChange) > 1e-4, qPrintable(QString::number(crossingChange)));
    QVERIFY(std::abs(lengthChange(QStringLiteral("BIFEMSH")) - crossingChange) < 1e-12);
    // A muscle wholly on the moving fragment (femur below the cut, tibia, calcaneus)
    // moves rigidly with it: no length change.
    QVERIFY(std::abs(lengthChange(QStringLiteral("MEDGAS"))) < 1e-12);
    QCOMPARE(document_->undoStack()->count(), 0);

    child<QAbstractButton>(QStringLiteral("applyOsteotomy"))->click();
    QVERIFY2(message().isEmpty(), qPrintable(message()));
    QCOMPARE(document_->undoStack()->count(), 1);
    QVERIFY2(compare_models(expected, model()).empty(), qPrintable(differences(expected, model())));
    QVERIFY(segment("femur_distal") >= 0);
    QCOMPARE(model().joints[model().find_joint("knee")].parent, segment("femur_distal"));

    // The knee: the tibia's frame where the engine puts it, turned 20 degrees about
    // the shaft with the distal femur.
    const State& after = document_->state();
    const int tibia = segment("tibia");
    QVERIFY((after.segment_to_root[tibia].translation - engine.segment_to_root[tibia].translation)
                .norm() < 1e-12);
    QVERIFY(matrixDistance(after.segment_to_root[tibia].rotation,
                           engine.segment_to_root[tibia].rotation) < 1e-12);
    QVERIFY((after.segment_to_root[tibia].translation - before.segment_to_root[tibia].translation)
                .norm() > 1e-4);
    const Eigen::Matrix3d turn =
        before.segment_to_root[tibia].rotation.transpose() * after.segment_to_root[tibia].rotation;
    QVERIFY(std::abs(Eigen::AngleAxisd(turn).angle() - degrees_to_radians(20.0)) < 1e-9);
    // The affected muscles: the one across the cut changed as the engine says, the
    // gastrocnemius kept its length.
    QVERIFY(std::abs(length(after, "BIFEMSH") - length(engine, "BIFEMSH")) < 1e-12);
    QVERIFY(std::abs(length(after, "BIFEMSH") - length(before, "BIFEMSH")) > 1e-4);
    QVERIFY(std::abs(length(after, "MEDGAS") - length(engine, "MEDGAS")) < 1e-12);
    QVERIFY(std::abs(length(after, "MEDGAS") - length(before, "MEDGAS")) < 1e-12);
    QVERIFY2(document_->procedure().contains(QStringLiteral("m:osteotomy{segment = \"femur\"")),
             qPrintable(document_->procedure()));
    // The tool follows the new model: the fragment is a bone it can cut.
    QVERIFY(child<QComboBox>(QStringLiteral("osteotomySegment"))
                ->findText(QStringLiteral("femur_distal")) >= 0);

    // Undo gives back the exact model, knee and lengths.
    document_->undoStack()->undo();
    QVERIFY2(compare_models(loaded_, model()).empty(), qPrintable(differences(loaded_, model())));
    const State& undone = document_->state();
    QCOMPARE(undone.segment_to_root[tibia].translation, before.segment_to_root[tibia].translation);
    QCOMPARE(undone.segment_to_root[tibia].rotation, before.segment_to_root[tibia].rotation);
    QCOMPARE(length(undone, "BIFEMSH"), length(before, "BIFEMSH"));
    QCOMPARE(length(undone, "MEDGAS"), length(before, "MEDGAS"));
    QVERIFY(child<QComboBox>(QStringLiteral("osteotomySegment"))
                ->findText(QStringLiteral("femur_distal")) < 0);
  }

  void badPlaneIsReportedWithoutEdit() {
    chooseSegment(QStringLiteral("femur"));
    auto* apply = child<QAbstractButton>(QStringLiteral("applyOsteotomy"));
    // Above the hip center: the hip and the knee on the same side of the plane.
    typeTriple(QStringLiteral("plane.point"), 0, 100, 0);
    typeTriple(QStringLiteral("plane.normal"), 0, 1, 0);
    Osteotomy op = femoralDerotation();
    op.point = Eigen::Vector3d(0.0, 0.1, 0.0);
    QString expectedError;
    QVERIFY(!document_->apply(op, &expectedError));
    QVERIFY(expectedError.contains(QStringLiteral("does not separate")));
    QVERIFY2(plan().contains(expectedError), qPrintable(plan()));
    apply->click();
    QCOMPARE(message(), expectedError);
    QCOMPARE(document_->undoStack()->count(), 0);
    QVERIFY2(compare_models(loaded_, model()).empty(), qPrintable(differences(loaded_, model())));
    QVERIFY(std::isnan(panel("momentAfter")));
    // A zero normal, and a field that is not a number: refused the same way.
    typeTriple(QStringLiteral("plane.point"), 0, -250, 0);
    typeTriple(QStringLiteral("plane.normal"), 0, 0, 0);
    apply->click();
    QVERIFY2(message().contains(QStringLiteral("normal must not be zero")), qPrintable(message()));
    type(child<QLineEdit>(QStringLiteral("plane.normal.y")), QStringLiteral("abc"));
    apply->click();
    QVERIFY2(message().contains(QStringLiteral("not a number")), qPrintable(message()));
    QCOMPARE(document_->undoStack()->count(), 0);
    QVERIFY2(compare_models(loaded_, model()).empty(), qPrintable(differences(loaded_, model())));
    // Fixed, the same fields apply.
    type(child<QLineEdit>(QStringLiteral("plane.normal.y")), QStringLiteral("1"));
    apply->click();
    QVERIFY2(message().isEmpty(), qPrintable(message()));
    QCOMPARE(document_->undoStack()->count(), 1);
  }

  void view3dFragmentsFollowTypedValues() {
    chooseSegment(QStringLiteral("femur"));
    QVERIFY(view3d());
    // The default plane cuts the femur in two: both fragments drawn, the moving one
    // where it is (no repositioning typed).
    const int fixedPolygons = fragmentPolygons(false);
    const int movingPolygons = fragmentPolygons(true);
    QVERIFY2(fixedPolygons > 100 && movingPolygons > 100,
             qPrintable(QStringLiteral("%1 %2").arg(fixedPolygons).arg(movingPolygons)));
    QVERIFY(transformDistance(fromRows(viewNumbers("movingMatrix")),
                              Eigen::Isometry3d::Identity()) < 1e-15);
    // Typed values move the fragment's actor: its matrix is the typed repositioning.
    typeTriple(QStringLiteral("translate"), 5, -3, 2);
    typeTriple(QStringLiteral("rotate.axis"), 1, 0, 0.5);
    type(child<QLineEdit>(QStringLiteral("rotate.angle")), QStringLiteral("30"));
    typeTriple(QStringLiteral("rotate.pivot"), 10, -220, 5);
    const Osteotomy op = typed();
    const Eigen::Isometry3d expected = repositioning(op);
    QVERIFY(transformDistance(expected, Eigen::Isometry3d::Identity()) > 0.1);
    QVERIFY(transformDistance(fromRows(viewNumbers("movingMatrix")), expected) < 1e-15);
    // The pivot stays put: x'(pivot) = pivot + t.
    QVERIFY((expected * op.pivot - op.pivot - Eigen::Vector3d(0.005, -0.003, 0.002)).norm() <
            1e-15);
    // The fragment box around it carries the same transform.
    QVERIFY(transformDistance(fromRows(viewNumbers("widgetTransform")), expected) < 1e-9);
    // The other side moving: the fragments change roles.
    child<QComboBox>(QStringLiteral("movingSide"))->setCurrentIndex(1);
    QCOMPARE(fragmentPolygons(true), fixedPolygons);
    QCOMPARE(fragmentPolygons(false), movingPolygons);
    QVERIFY(transformDistance(fromRows(viewNumbers("movingMatrix")), expected) < 1e-15);
    // A refused plane: the bone drawn whole, no fragment, but the plane still draggable.
    typeTriple(QStringLiteral("plane.point"), 0, 100, 0);
    QVERIFY(viewNumbers("movingMatrix").empty());
    QCOMPARE(fragmentPolygons(true), 0);
    QVERIFY(dragPlane(Eigen::Vector3d(0, -0.2, 0), Eigen::Vector3d(0, 1, 0)));
    QVERIFY2(plan().contains(QStringLiteral("joints hip;")), qPrintable(plan()));
    QVERIFY(fragmentPolygons(true) > 100);
    QCOMPARE(document_->undoStack()->count(), 0);  // looking is not an edit
  }

  void draggingThePlaneTypesIt() {
    chooseSegment(QStringLiteral("femur"));
    // The widget shows the typed plane: the default, and then a typed one.
    const Eigen::Vector3d defaultPoint = typedTriple(QStringLiteral("plane.point"), 1000.0);
    Eigen::Vector3d origin, normal;
    std::tie(origin, normal) = widgetPlane();
    QVERIFY((origin - defaultPoint).norm() < 1e-12);
    const Eigen::Vector3d typedNormal = typedTriple(QStringLiteral("plane.normal"), 1.0);
    QVERIFY((normal - typedNormal.normalized()).norm() < 1e-12);
    typeTriple(QStringLiteral("plane.point"), 0, -200, 0);
    typeTriple(QStringLiteral("plane.normal"), 0, 2, 0);
    std::tie(origin, normal) = widgetPlane();
    QVERIFY((origin - Eigen::Vector3d(0, -0.2, 0)).norm() < 1e-15);
    QVERIFY((normal - Eigen::Vector3d(0, 1, 0)).norm() < 1e-15);
    // A derotation to see in the panel, the pivot and the axis on the plane.
    type(child<QLineEdit>(QStringLiteral("rotate.angle")), QStringLiteral("20"));
    typeTriple(QStringLiteral("plane.normal"), 0, 1, 0);
    typeTriple(QStringLiteral("rotate.axis"), 0, 1, 0);
    typeTriple(QStringLiteral("rotate.pivot"), 0, -200, 0);
    const double afterBefore = panel("momentAfter");

    // A drag, through the representation and the widget's events: tilted, lower.
    const Eigen::Vector3d dragged(0.004, -0.27, -0.003);
    const Eigen::Vector3d tilt = Eigen::Vector3d(0.15, 1.0, -0.1).normalized();
    QVERIFY(dragPlane(dragged, tilt));
    QVERIFY((typedTriple(QStringLiteral("plane.point"), 1000.0) - dragged).norm() < 1e-9);
    QVERIFY((typedTriple(QStringLiteral("plane.normal"), 1.0) - tilt).norm() < 1e-9);
    // The pivot and the axis were on the plane: they go with it.
    QVERIFY((typedTriple(QStringLiteral("rotate.pivot"), 1000.0) - dragged).norm() < 1e-9);
    QVERIFY((typedTriple(QStringLiteral("rotate.axis"), 1.0) - tilt).norm() < 1e-9);
    // What moves and the live panel follow: the engine's numbers for the typed plane.
    const int below = pathPointsAbove(dragged, -tilt);  // the knee's side: the normal points up
    QVERIFY2(plan().contains(QStringLiteral("joints knee; %1 path points").arg(below)),
             qPrintable(plan()));
    const double engineAfter =
        momentAfter(typed(), child<QComboBox>(QStringLiteral("effectCoordinate"))->currentIndex());
    QVERIFY(std::abs(panel("momentAfter") - engineAfter) < 1e-12);
    QVERIFY(std::abs(panel("momentAfter") - afterBefore) > 1e-6);

    // With the mouse: press on the plane beside its normal arrow and push it along the
    // normal (up on the screen); the fields are the widget's plane.
    auto* vtk = view3d()->findChild<QWidget*>(QStringLiteral("osteotomyVtk"));
    QVERIFY(vtk);
    QTest::qWait(100);
    auto onScreen = [&](const Eigen::Vector3d& x) {
      QPointF at;
      QMetaObject::invokeMethod(view3d(), "screenPosition", Q_RETURN_ARG(QPointF, at),
                                Q_ARG(QVariantList, list(x)));
      return at;
    };
    const Eigen::Vector3d across = tilt.cross(Eigen::Vector3d::UnitZ()).normalized();
    const QPoint from = onScreen(dragged + 0.02 * across).toPoint();
    QVERIFY((QPointF(from) - onScreen(dragged)).manhattanLength() > 8);
    const QPoint to = from + QPoint(0, -30);
    QVERIFY2(vtk->rect().contains(from) && vtk->rect().contains(to),
             qPrintable(QStringLiteral("%1,%2 in %3x%4").arg(from.x()).arg(from.y())
                            .arg(vtk->width()).arg(vtk->height())));
    QTest::mousePress(vtk, Qt::LeftButton, Qt::NoModifier, from);
    for (int s = 1; s <= 5; ++s) dragTo(vtk, from + (to - from) * s / 5);
    QTest::mouseRelease(vtk, Qt::LeftButton, Qt::NoModifier, to);
    std::tie(origin, normal) = widgetPlane();
    QVERIFY2((origin - dragged).norm() > 1e-4 || (normal - tilt).norm() > 1e-3,
             "the mouse did not move the plane");
    QVERIFY((typedTriple(QStringLiteral("plane.point"), 1000.0) - origin).norm() < 1e-9);
    QVERIFY((typedTriple(QStringLiteral("plane.normal"), 1.0) - normal).norm() < 1e-9);
    QCOMPARE(document_->undoStack()->count(), 0);
  }

  void draggingTheFragmentTypesItAndApplies() {
    chooseSegment(QStringLiteral("femur"));
    typeTriple(QStringLiteral("plane.point"), 0, -250, 0);
    typeTriple(QStringLiteral("plane.normal"), 0, 1, 0);
    typeTriple(QStringLiteral("rotate.pivot"), 0, -250, 0);
    typeTriple(QStringLiteral("rotate.axis"), 0, 1, 0);
    auto* groups = child<QComboBox>(QStringLiteral("effectGroup"));
    groups->setCurrentIndex(groups->findText(QStringLiteral("knee_bend")));
    const int kneeAngle = model().find_coordinate("knee_angle");
    document_->setCoordinate(kneeAngle, degrees_to_radians(-30.0));
    // The box is the fragment mode's: not draggable while the plane is.
    const Eigen::Isometry3d identity = Eigen::Isometry3d::Identity();
    QVERIFY(!dragFragment(identity));
    child<QAbstractButton>(QStringLiteral("dragFragment"))->click();
    QVERIFY(!dragPlane(Eigen::Vector3d(0, -0.2, 0), Eigen::Vector3d(0, 1, 0)));

    // A known drag: 12 degrees about a slanted axis through a point off the pivot,
    // and a shift.
    const Eigen::Vector3d pivot(0.0, -0.25, 0.0);
    const Eigen::Vector3d centre(0.01, -0.33, 0.004);
    Eigen::Isometry3d moved = Eigen::Isometry3d::Identity();
    moved.linear() =
        Eigen::AngleAxisd(degrees_to_radians(12.0), Eigen::Vector3d(0.3, 1.0, -0.2).normalized())
            .toRotationMatrix();
    moved.translation() = centre - moved.linear() * centre + Eigen::Vector3d(0.006, -0.004, 0.003);
    QVERIFY(dragFragment(moved));
    // The typed repositioning is the drag, about the typed pivot.
    const Osteotomy op = typed();
    QVERIFY((op.pivot - pivot).norm() < 1e-15);
    QVERIFY((op.translation - (moved * pivot - pivot)).norm() < 1e-9);
    const Eigen::Matrix3d rotation =
        Eigen::AngleAxisd(op.angle, op.axis.normalized()).toRotationMatrix();
    QVERIFY2(matrixDistance(rotation, moved.linear()) < 1e-9,
             qPrintable(QString::number(matrixDistance(rotation, moved.linear()))));
    QVERIFY(op.axis.dot(Eigen::Vector3d::UnitY()) > 0);  // the typed axis's sense kept
    QVERIFY(std::abs(radians_to_degrees(op.angle) - 12.0) < 1e-9);
    QVERIFY(transformDistance(repositioning(op), moved) < 1e-9);
    // The fragment's actor and box are where the typed values put them.
    QVERIFY(transformDistance(fromRows(viewNumbers("movingMatrix")), repositioning(op)) < 1e-15);
    QVERIFY(transformDistance(fromRows(viewNumbers("widgetTransform")), moved) < 1e-9);
    // The live panel: the engine's numbers for the typed operation.
    Model cut = loaded_;
    apply_operation(cut, loaded_, op, render::cut_segment_bones);
    State engine(cut);
    engine.q = document_->state().q;
    evaluate_pose(cut, engine);
    const std::vector<int>& kneeBend = model().groups[model().find_group("knee_bend")].muscles;
    QVERIFY(std::abs(panel("momentAfter") - total_moment(engine, kneeBend, kneeAngle)) < 1e-12);
    QVERIFY(std::abs(panel("momentAfter") - panel("momentBefore")) > 1e-3);
    QCOMPARE(document_->undoStack()->count(), 0);

    // Apply: one edit, the model the engine makes, the tibia moved by the drag.
    const State before = document_->state();
    child<QAbstractButton>(QStringLiteral("applyOsteotomy"))->click();
    QVERIFY2(message().isEmpty(), qPrintable(message()));
    QCOMPARE(document_->undoStack()->count(), 1);
    QVERIFY2(compare_models(cut, model()).empty(), qPrintable(differences(cut, model())));
    const int tibia = segment("tibia");
    const int femur = segment("femur");
    auto isometry = [](const RigidTransform& t) {
      Eigen::Isometry3d i = Eigen::Isometry3d::Identity();
      i.linear() = t.rotation;
      i.translation() = t.translation;
      return i;
    };
    // In the root frame: tibia' = F moved F^-1 tibia, the femur F where it was.
    const Eigen::Isometry3d femurToRoot = isometry(before.segment_to_root[femur]);
    const Eigen::Isometry3d expectedTibia =
        femurToRoot * moved * femurToRoot.inverse() * isometry(before.segment_to_root[tibia]);
    const State& after = document_->state();
    QVERIFY(transformDistance(isometry(after.segment_to_root[femur]), femurToRoot) < 1e-12);
    QVERIFY2(transformDistance(isometry(after.segment_to_root[tibia]), expectedTibia) < 1e-9,
             qPrintable(QString::number(
                 transformDistance(isometry(after.segment_to_root[tibia]), expectedTibia))));
    QVERIFY(transformDistance(isometry(after.segment_to_root[tibia]),
                              isometry(before.segment_to_root[tibia])) > 1e-3);
    document_->undoStack()->undo();
    QVERIFY2(compare_models(loaded_, model()).empty(), qPrintable(differences(loaded_, model())));
  }

  // The tool with a varus cut of the proximal femur in its 3D view, for the README
  // (docs/images/osteotomy-tool.png, saved by saveDocsImage).
  void screenshotOfTheTool() {
    window_->resize(1600, 1000);
    chooseSegment(QStringLiteral("femur"));
    typeTriple(QStringLiteral("plane.point"), 0, -120, 0);
    typeTriple(QStringLiteral("plane.normal"), 0, 1, 0);
    typeTriple(QStringLiteral("rotate.pivot"), 0, -120, 0);
    typeTriple(QStringLiteral("rotate.axis"), 1, 0, 0);
    type(child<QLineEdit>(QStringLiteral("rotate.angle")), QStringLiteral("15"));
    typeTriple(QStringLiteral("translate"), 0, -10, 0);
    auto* groups = child<QComboBox>(QStringLiteral("effectGroup"));
    groups->setCurrentIndex(groups->findText(QStringLiteral("hip_abd")));
    QVERIFY(fragmentPolygons(true) > 100);
    QVERIFY(std::isfinite(panel("momentAfter")));
    QTest::qWait(300);
    const QImage image = window_->grab().toImage();
    QVERIFY(testing::saveDocsImage(image, QStringLiteral("osteotomy-tool.png")));
  }
};

int main(int argc, char** argv) {
  OsteotomyToolTest tests;
  return testing::runTests(tests, argc, argv);
}

#include "OsteotomyToolTest.moc"
