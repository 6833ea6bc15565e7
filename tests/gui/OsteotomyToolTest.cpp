// The osteotomy tool in the host, on the shipped model: a plane typed across the
// femoral shaft and a 20 degree derotation about the shaft axis, applied with the
// button. The knee (the tibia's place) and the muscles' lengths in the session are
// checked against the engine on a copy of the model with the same Osteotomy applied
// directly, the live panel's before and after against the engine too, and undo must
// give back the exact model and pose. A plane that does not separate the hip from the
// knee is refused with the operation's message and changes nothing.
#include <QAbstractButton>
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QUndoStack>
#include <cmath>

#include "GuiTestMain.h"
#include "ToolTestSupport.h"
#include "gui/logic/DocumentSession.h"
#include "gui/logic/PluginRegistry.h"
#include "gui/widgets/MainWindow.h"
#include "model/Evaluation.h"
#include "model/Kinematics.h"
#include "model/ModelCompare.h"
#include "model/Units.h"
#include "surgery/Operation.h"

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
    apply_operation(expected, loaded_, op);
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
};

int main(int argc, char** argv) {
  OsteotomyToolTest tests;
  return testing::runTests(tests, argc, argv);
}

#include "OsteotomyToolTest.moc"
