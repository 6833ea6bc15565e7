// The motion player tool in the host, on the shipped model: the walk of ../shared/data
// scrubbed to a frame poses the session at exactly the mapped and clamped values of that
// frame (apply_motion_frame), which the viewer shows; Play moves the play head and Pause
// stops it where it is, with nothing on the undo stack; a motion that does not loop stops
// at its end, one that loops wraps; a mapping with an unknown coordinate shows its line and
// the old one stays; a malformed motion shows file:line. How far the play head moves in a
// given time (the speed, the wrap) is MotionPlayback's, tested with exact seconds in
// tests/plugins/test_motion_playback.cpp: here nothing depends on how fast the machine
// is, only on what eventually happens. The walk's tests skip when ../shared/data is
// absent; a small motion written here covers the rest.
#include <QCheckBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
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
#include "reconsim/io/CoordinateMapping.h"
#include "reconsim/io/MotionFile.h"
#include "reconsim/model/State.h"
#include "reconsim/model/Units.h"

using namespace reconsim;
using namespace reconsim::gui;
using namespace reconsim::gui::testing;

namespace {

const QString kModel = QStringLiteral(RECONSIM_TEST_MODEL);
const QString kWalk =
    QStringLiteral(RECONSIM_SHARED_DATA_DIR "/opensim-models/subject01_walk1_ik.mot");
constexpr double kExact = 1e-12;  // the tool's pose is the library's, not a re-derivation

// A small motion of the 1990 model's own coordinates (identity by name), in degrees.
const char* const kSmallMotion =
    "small\n"
    "version=1\n"
    "nRows=3\n"
    "nColumns=3\n"
    "inDegrees=yes\n"
    "endheader\n"
    "time\tknee_angle\thip_flexion\n"
    "0\t-10\t20\n"
    "0.5\t-20\t25\n"
    "1\t-30\t30\n";
// The same with its second row one value short: line 9.
const char* const kMalformedMotion =
    "small\n"
    "version=1\n"
    "nRows=3\n"
    "nColumns=3\n"
    "inDegrees=yes\n"
    "endheader\n"
    "time\tknee_angle\thip_flexion\n"
    "0\t-10\t20\n"
    "0.5\t-20\n"
    "1\t-30\t30\n";
constexpr int kMalformedLine = 9;
// Columns neither of the 1990 model nor of OpenSim's gait models.
const char* const kForeignMotion =
    "foreign\n"
    "endheader\n"
    "time\tbend\n"
    "0\t-0.25\n"
    "1\t-0.5\n";

bool writeFile(const QString& path, const char* text) {
  QFile f(path);
  if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate)) return false;
  return f.write(text) == static_cast<qint64>(std::strlen(text));
}

// The line (1-based) of `text` that starts with `prefix`, 0 when none does.
int lineStarting(const QString& text, const QString& prefix) {
  const QStringList lines = text.split(QLatin1Char('\n'));
  for (int i = 0; i < lines.size(); ++i) {
    if (lines[i].startsWith(prefix)) return i + 1;
  }
  return 0;
}

}  // namespace

class MotionPlayerTest : public QObject {
  Q_OBJECT

 private:
  PluginRegistry plugins_;
  std::unique_ptr<MainWindow> window_;
  DocumentSession* document_ = nullptr;

  QWidget* player() const {
    QWidget* tool = window_->toolWidget(QStringLiteral("motion_player"));
    if (!tool || tool->objectName() == QStringLiteral("motionPlayer")) return tool;
    return tool->findChild<QWidget*>(QStringLiteral("motionPlayer"));  // in a wrapper
  }
  template <typename T>
  T* child(const QString& name) const {
    T* w = player()->findChild<T*>(name);
    if (!w) qWarning("no motion player widget %s", qPrintable(name));
    return w;
  }
  const Model& model() const { return document_->model(); }
  int coordinate(const char* name) const { return model().find_coordinate(name); }

  bool openMotion(const QString& path) const {
    bool ok = false;
    QMetaObject::invokeMethod(player(), "openMotion", Q_RETURN_ARG(bool, ok),
                              Q_ARG(QString, path));
    return ok;
  }
  double currentTime() const {
    double t = 0.0;
    QMetaObject::invokeMethod(player(), "currentTime", Q_RETURN_ARG(double, t));
    return t;
  }
  bool isPlaying() const {
    bool playing = false;
    QMetaObject::invokeMethod(player(), "isPlaying", Q_RETURN_ARG(bool, playing));
    return playing;
  }
  QString status() const { return child<QLabel>(QStringLiteral("status"))->text(); }
  QString mappingError() const { return child<QLabel>(QStringLiteral("mappingError"))->text(); }

  // The pose the library gives for the walk's frame with the built-in mapping.
  State expectedFrame(const Motion& walk, std::size_t frame) const {
    const ResolvedMapping mapping =
        resolve_mapping(opensim_gait_to_lower_limb_1990(), model(), walk);
    State state(model());
    state.q = document_->state().q;
    apply_motion_frame(model(), walk, mapping, frame, state);
    return state;
  }
  // The session's knee, hip flexion and ankle equal `expected`'s.
  void compareDriven(const State& expected, const char* where) const {
    for (const char* name : {"knee_angle", "hip_flexion", "ankle_angle"}) {
      const int c = coordinate(name);
      QVERIFY(c >= 0);
      const double got = document_->state().q[c], want = expected.q[c];
      QVERIFY2(std::abs(got - want) <= kExact,
               qPrintable(QStringLiteral("%1 %2: %3, expected %4")
                              .arg(where, name)
                              .arg(got, 0, 'g', 17)
                              .arg(want, 0, 'g', 17)));
    }
  }

 private slots:
  void init() {
    plugins_.discover(pluginSearchPath({}));
    QVERIFY2(plugins_.find(QStringLiteral("motion_player")), "the motion player plugin is missing");
    window_ = std::make_unique<MainWindow>(GuiOptions{}, plugins_);
    window_->setInteractive(false);
    document_ = window_->openModel(kModel);
    QVERIFY2(document_, qPrintable(window_->lastError()));
    window_->resize(1400, 1000);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    QVERIFY(player());
    QTest::qWait(100);
  }

  void cleanup() { window_.reset(); }

  void scrubbingSetsMappedClampedPose() {
    if (!QFileInfo::exists(kWalk)) QSKIP("../shared/data/opensim-models is absent");
    QVERIFY2(openMotion(kWalk), qPrintable(status()));
    const Motion walk = read_motion(kWalk.toStdString());
    // The walk's columns are OpenSim's (hip_flexion_r, ...): the built-in gait mapping.
    QCOMPARE(child<QPlainTextEdit>(QStringLiteral("mappingText"))->toPlainText(),
             QString::fromStdString(opensim_gait_to_lower_limb_1990_text()));
    QVERIFY2(mappingError().isEmpty(), qPrintable(mappingError()));
    auto* slider = child<QSlider>(QStringLiteral("timeSlider"));
    QCOMPARE(slider->maximum(), static_cast<int>(walk.frame_count()) - 1);
    // Opening poses the first frame.
    compareDriven(expectedFrame(walk, 0), "opened");

    // A frame where the walk's knee is hyperextended (above the 1990 range's 0): clamped.
    const int kneeColumn = walk.find_column("knee_angle_r");
    QVERIFY(kneeColumn >= 0);
    int hyperextended = -1;
    for (std::size_t f = 0; f < walk.frame_count() && hyperextended < 0; ++f) {
      if (walk.rows[f][kneeColumn] > 0.0) hyperextended = static_cast<int>(f);
    }
    QVERIFY2(hyperextended >= 0, "the walk never extends the knee past 0");
    // The clamp is reported, once, in the status line.
    QVERIFY2(status().contains(QStringLiteral("Clamped")) &&
                 status().contains(QStringLiteral("knee_angle")),
             qPrintable(status()));

    auto* kneeSpin = window_->toolWidget(QStringLiteral("viewer"))
                         ->findChild<QDoubleSpinBox*>(QStringLiteral("spin.knee_angle"));
    QVERIFY(kneeSpin);
    const int last = static_cast<int>(walk.frame_count()) - 1;
    for (const int k : {37, hyperextended, 105, last, 1}) {
      slider->setValue(k);
      const State expected = expectedFrame(walk, static_cast<std::size_t>(k));
      compareDriven(expected, qPrintable(QStringLiteral("frame %1").arg(k)));
      QCOMPARE(currentTime(), walk.time[k]);
      // The viewer follows the session (its spin box shows degrees to 0.1).
      QVERIFY(std::abs(kneeSpin->value() -
                       radians_to_degrees(expected.q[coordinate("knee_angle")])) < 0.051);
      QVERIFY(child<QLabel>(QStringLiteral("timeLabel"))
                  ->text()
                  .contains(QStringLiteral("frame %1 / %2").arg(k + 1).arg(walk.frame_count())));
    }
    // One frame is one pose change for the other tools, however many coordinates it sets.
    QSignalSpy poseChanges(window_->session(), &sdk::ModelSession::poseChanged);
    slider->setValue(hyperextended);
    QCOMPARE(poseChanges.count(), 1);
    QCOMPARE(document_->state().q[coordinate("knee_angle")],
             model().coordinates[coordinate("knee_angle")].clamp(1.0));  // the range's top
    // Scrubbing is posing, not editing.
    QCOMPARE(document_->undoStack()->count(), 0);
    QVERIFY(!document_->isModified());
  }

  void playAdvancesAndPauseStops() {
    if (!QFileInfo::exists(kWalk)) QSKIP("../shared/data/opensim-models is absent");
    QVERIFY2(openMotion(kWalk), qPrintable(status()));
    const Motion walk = read_motion(kWalk.toStdString());
    child<QSlider>(QStringLiteral("timeSlider"))->setValue(0);
    child<QDoubleSpinBox>(QStringLiteral("speed"))->setValue(2.0);
    const double start = currentTime();
    QCOMPARE(start, walk.time.front());
    auto* play = child<QPushButton>(QStringLiteral("playPause"));
    play->click();
    QVERIFY(isPlaying());
    QCOMPARE(play->text(), QStringLiteral("Pause"));
    QTRY_VERIFY_WITH_TIMEOUT(currentTime() > start, 10000);
    play->click();  // Pause
    QVERIFY(!isPlaying());
    QCOMPARE(play->text(), QStringLiteral("Play"));
    const double paused = currentTime();
    QVERIFY2(paused > start && paused <= walk.time.back(), qPrintable(QString::number(paused)));
    // The pose is the motion's at the play head (between frames: interpolated, clamped).
    const ResolvedMapping mapping =
        resolve_mapping(opensim_gait_to_lower_limb_1990(), model(), walk);
    State expected(model());
    expected.q = document_->state().q;
    apply_motion_time(model(), walk, mapping, paused, expected);
    compareDriven(expected, "paused");

    // Paused: the time stays.
    QTest::qWait(200);
    QCOMPARE(currentTime(), paused);
    // Playing wrote nothing to the undo stack.
    QCOMPARE(document_->undoStack()->count(), 0);
    QVERIFY(!document_->isModified());
  }

  void loopWrapsAndNoLoopStopsAtTheEnd() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("small.mot"));
    QVERIFY(writeFile(path, kSmallMotion));
    QVERIFY2(openMotion(path), qPrintable(status()));
    // Columns named like the model's coordinates: identity by name, 1 s long.
    QVERIFY2(mappingError().isEmpty(), qPrintable(mappingError()));
    QVERIFY(std::abs(document_->state().q[coordinate("knee_angle")] - degrees_to_radians(-10.0)) <
            kExact);
    auto* slider = child<QSlider>(QStringLiteral("timeSlider"));
    auto* loop = child<QCheckBox>(QStringLiteral("loop"));
    auto* play = child<QPushButton>(QStringLiteral("playPause"));
    child<QDoubleSpinBox>(QStringLiteral("speed"))->setValue(4.0);

    // Without loop: from the last frame but one, it plays to the end and stops there.
    loop->setChecked(false);
    slider->setValue(1);
    play->click();
    QTRY_VERIFY_WITH_TIMEOUT(!isPlaying(), 10000);
    QCOMPARE(currentTime(), 1.0);
    QVERIFY(std::abs(document_->state().q[coordinate("knee_angle")] - degrees_to_radians(-30.0)) <
            kExact);

    // With loop, from the middle: it passes the end, wraps to the start and goes on, so
    // the play head comes back below where it started while still playing.
    // At 1x the play head stays below the middle for half a second of each cycle, long
    // enough for QTRY's polling to see it however slowly the viewer draws.
    loop->setChecked(true);
    child<QDoubleSpinBox>(QStringLiteral("speed"))->setValue(1.0);
    slider->setValue(1);
    const double middle = currentTime();
    QCOMPARE(middle, 0.5);
    play->click();
    QTRY_VERIFY_WITH_TIMEOUT(currentTime() < middle, 10000);
    QVERIFY(isPlaying());
    play->click();
    QVERIFY(!isPlaying());
    QCOMPARE(document_->undoStack()->count(), 0);
  }

  void badMappingShowsItsLineAndKeepsTheOld() {
    if (!QFileInfo::exists(kWalk)) QSKIP("../shared/data/opensim-models is absent");
    QVERIFY2(openMotion(kWalk), qPrintable(status()));
    const Motion walk = read_motion(kWalk.toStdString());
    auto* text = child<QPlainTextEdit>(QStringLiteral("mappingText"));
    auto* apply = child<QPushButton>(QStringLiteral("applyMapping"));
    const QString original = text->toPlainText();
    const int kneeLine = lineStarting(original, QStringLiteral("knee_angle_r ->"));
    QVERIFY(kneeLine > 0);

    // The knee's entry onto a coordinate the model does not have.
    QString edited = original;
    edited.replace(QStringLiteral("knee_angle_r -> knee_angle"),
                   QStringLiteral("knee_angle_r -> knee_bend"));
    text->setPlainText(edited);
    apply->click();
    QVERIFY2(mappingError().contains(QStringLiteral("mapping:%1:").arg(kneeLine)) &&
                 mappingError().contains(QStringLiteral("knee_bend")),
             qPrintable(mappingError()));
    // The old mapping still drives the pose.
    child<QSlider>(QStringLiteral("timeSlider"))->setValue(60);
    compareDriven(expectedFrame(walk, 60), "after the bad mapping");

    // A good edit applies: the knee 5 degrees more extended where that stays in range.
    edited = original;
    edited.replace(QStringLiteral("knee_angle_r -> knee_angle"),
                   QStringLiteral("knee_angle_r -> knee_angle offset -5"));
    text->setPlainText(edited);
    apply->click();
    QVERIFY2(mappingError().isEmpty(), qPrintable(mappingError()));
    const int knee = coordinate("knee_angle");
    const double recorded = degrees_to_radians(walk.rows[60][walk.find_column("knee_angle_r")]);
    QVERIFY(std::abs(document_->state().q[knee] -
                     model().coordinates[knee].clamp(recorded - degrees_to_radians(5.0))) < kExact);
    QCOMPARE(document_->undoStack()->count(), 0);
  }

  void malformedMotionShowsFileAndLine() {
    QTemporaryDir dir;
    const QString good = dir.filePath(QStringLiteral("small.mot"));
    const QString bad = dir.filePath(QStringLiteral("bad.mot"));
    QVERIFY(writeFile(good, kSmallMotion));
    QVERIFY(writeFile(bad, kMalformedMotion));
    QVERIFY2(openMotion(good), qPrintable(status()));
    child<QSlider>(QStringLiteral("timeSlider"))->setValue(2);
    const std::vector<double> pose = document_->state().q;

    QVERIFY(!openMotion(bad));
    QVERIFY2(status().contains(bad + QStringLiteral(":%1:").arg(kMalformedLine)),
             qPrintable(status()));
    // The good motion stays, and still scrubs.
    QCOMPARE(child<QLabel>(QStringLiteral("motionName"))->text(), QStringLiteral("small.mot"));
    QVERIFY(document_->state().q == pose);
    child<QSlider>(QStringLiteral("timeSlider"))->setValue(1);
    QVERIFY(std::abs(document_->state().q[coordinate("hip_flexion")] - degrees_to_radians(25.0)) <
            kExact);
    // A file that is not there: its name, no crash.
    const QString missing = dir.filePath(QStringLiteral("missing.mot"));
    QVERIFY(!openMotion(missing));
    QVERIFY2(status().contains(missing), qPrintable(status()));
  }

  void motionOfAnotherModelWaitsForItsMapping() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("foreign.mot"));
    QVERIFY(writeFile(path, kForeignMotion));
    const std::vector<double> pose = document_->state().q;
    // It opens, but the default (OpenSim gait) mapping does not bind: its first entry's
    // column is missing. The error names that line; nothing moves, Play is off.
    QVERIFY2(openMotion(path), qPrintable(status()));
    const QString text = child<QPlainTextEdit>(QStringLiteral("mappingText"))->toPlainText();
    const int first = lineStarting(text, QStringLiteral("hip_flexion_r ->"));
    QVERIFY(first > 0);
    QVERIFY2(mappingError().contains(QStringLiteral("mapping:%1:").arg(first)) &&
                 mappingError().contains(QStringLiteral("hip_flexion_r")),
             qPrintable(mappingError()));
    QVERIFY(child<QWidget>(QStringLiteral("mappingPanel"))->isVisible());
    QVERIFY(!child<QPushButton>(QStringLiteral("playPause"))->isEnabled());
    QVERIFY(document_->state().q == pose);
    // The user maps its column (radians: no inDegrees) and it plays.
    QVERIFY(child<QPushButton>(QStringLiteral("applyMapping"))->isEnabled());
    child<QPlainTextEdit>(QStringLiteral("mappingText"))
        ->setPlainText(QStringLiteral("bend -> knee_angle scale 2\n"));
    child<QPushButton>(QStringLiteral("applyMapping"))->click();
    QVERIFY2(mappingError().isEmpty(), qPrintable(mappingError()));
    QVERIFY(child<QPushButton>(QStringLiteral("playPause"))->isEnabled());
    QVERIFY(std::abs(document_->state().q[coordinate("knee_angle")] - (-0.5)) < kExact);
    child<QSlider>(QStringLiteral("timeSlider"))->setValue(1);
    QVERIFY(std::abs(document_->state().q[coordinate("knee_angle")] - (-1.0)) < kExact);
    QCOMPARE(document_->undoStack()->count(), 0);
  }

  void viewerDrawsThePlayedPose() {
    QTemporaryDir dir;
    QString path = dir.filePath(QStringLiteral("small.mot"));
    if (QFileInfo::exists(kWalk)) {
      path = kWalk;
    } else {
      QVERIFY(writeFile(path, kSmallMotion));
    }
    QVERIFY2(openMotion(path), qPrintable(status()));
    window_->findChild<QWidget*>(QStringLiteral("tool.motion_player"))->raise();
    QWidget* viewer = window_->toolWidget(QStringLiteral("viewer"));
    auto frameImage = [viewer] {
      QImage image;
      QMetaObject::invokeMethod(viewer, "grabFrame", Q_RETURN_ARG(QImage, image));
      return image;
    };
    auto* slider = child<QSlider>(QStringLiteral("timeSlider"));
    slider->setValue(0);
    QTest::qWait(100);
    const QImage first = frameImage();
    slider->setValue(slider->maximum() / 2);
    QTest::qWait(100);
    const QImage middle = frameImage();
    QVERIFY(!first.isNull() && first.size() == middle.size());
    QVERIFY2(first != middle, "the viewer did not draw the new pose");
    const QByteArray screenshot = qgetenv("RECONSIM_MOTION_PLAYER_SCREENSHOT");
    if (!screenshot.isEmpty()) {
      QVERIFY(window_->grab().toImage().save(QString::fromLocal8Bit(screenshot)));
    }
  }
};

int main(int argc, char** argv) {
  MotionPlayerTest tests;
  return runTests(tests, argc, argv);
}

#include "MotionPlayerTest.moc"
