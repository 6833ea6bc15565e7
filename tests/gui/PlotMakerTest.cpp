// The plot maker tool in the host on the shipped model: its curves are the
// engine's (compute_plot on the session's model and pose), snapshots keep the
// curves of before an edit, the live ones follow edits and the pose, the cursor
// reads the curves, and the plot is exported as PNG, SVG, PDF and CSV.
#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QImage>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMouseEvent>
#include <QOpenGLWidget>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QUndoStack>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "GuiTestMain.h"
#include "ToolTestSupport.h"
#include "gui/logic/ActiveSession.h"
#include "gui/logic/DocumentSession.h"
#include "common/PluginRegistry.h"
#include "gui/logic/Workspace.h"
#include "gui/widgets/MainWindow.h"
#include "reconsim/model/Units.h"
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

// What the user chooses in the plot maker's menus, and the same as a PlotSpec.
struct Choice {
  Quantity quantity = Quantity::Moment;
  std::string coordinate;
  double fromDegrees = 0.0, toDegrees = 0.0;
  int points = 50;
  std::vector<std::string> muscles, groups;  // in the model's order
  bool members = false;

  PlotSpec spec() const {
    PlotSpec s;
    s.quantity = quantity;
    s.coordinate = coordinate;
    s.from = degrees_to_radians(fromDegrees);
    s.to = degrees_to_radians(toDegrees);
    s.points = points;
    s.muscles = muscles;
    s.groups = groups;
    s.group_members = members;
    return s;
  }
};

QByteArray readAll(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

}  // namespace

class PlotMakerTest : public QObject {
  Q_OBJECT

 private:
  PluginRegistry plugins_;
  std::unique_ptr<MainWindow> window_;
  DocumentSession* document_ = nullptr;

  QWidget* plotMaker() const { return window_->toolWidget(QStringLiteral("plot_maker")); }
  template <class T>
  T* child(const char* name) const {
    T* widget = plotMaker()->findChild<T*>(QLatin1String(name));
    if (!widget) qWarning("no plot maker widget %s", name);
    return widget;
  }
  ActiveSession* session() const { return window_->session(); }
  int coordinate(const char* name) const { return document_->model().find_coordinate(name); }

  // Sets the menus as a user would.
  void choose(const Choice& c) {
    auto* quantity = child<QComboBox>("quantity");
    quantity->setCurrentIndex(quantity->findData(QString(to_string(c.quantity))));
    auto* coordinate = child<QComboBox>("coordinate");
    coordinate->setCurrentIndex(coordinate->findText(QString::fromStdString(c.coordinate)));
    child<QDoubleSpinBox>("from")->setValue(c.fromDegrees);
    child<QDoubleSpinBox>("to")->setValue(c.toDegrees);
    child<QSpinBox>("points")->setValue(c.points);
    auto check = [](QListWidget* list, const std::vector<std::string>& names) {
      for (int i = 0; i < list->count(); ++i) {
        const std::string name = list->item(i)->text().toStdString();
        const bool on = std::find(names.begin(), names.end(), name) != names.end();
        list->item(i)->setCheckState(on ? Qt::Checked : Qt::Unchecked);
      }
    };
    check(child<QListWidget>("muscles"), c.muscles);
    check(child<QListWidget>("groups"), c.groups);
    child<QCheckBox>("groupMembers")->setChecked(c.members);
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
  double cursorX() const {
    double x = 0;
    QMetaObject::invokeMethod(plotMaker(), "cursorX", Q_RETURN_ARG(double, x));
    return x;
  }
  QString message() const { return child<QLabel>("message")->text(); }

  // The live curves are exactly compute_plot's on the session's model and pose.
  void expectLiveCurvesAreEngines(const PlotSpec& spec) {
    const PlotData expected = compute_plot(session()->model(), session()->state(), spec);
    const std::vector<Curve> shown = curves();
    std::vector<Curve> live;
    for (const Curve& c : shown) {
      if (!c.snapshot) live.push_back(c);
    }
    QCOMPARE(live.size(), expected.curves.size());
    for (std::size_t i = 0; i < live.size(); ++i) {
      QCOMPARE(live[i].label, QString::fromStdString(expected.curves[i].label));
      QVERIFY2(sameBits(live[i].x, expected.curves[i].x), qPrintable(live[i].label));
      QVERIFY2(sameBits(live[i].y, expected.curves[i].y), qPrintable(live[i].label));
    }
  }

 private slots:
  void init() {
    plugins_.discover(pluginSearchPath({}));
    window_ = std::make_unique<MainWindow>(GuiOptions{}, plugins_);
    window_->setInteractive(false);
    document_ = window_->openModel(kModel);
    QVERIFY2(document_, qPrintable(window_->lastError()));
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    QVERIFY2(plotMaker(), "the plot_maker tool is not loaded");
    QTest::qWait(200);
  }

  void cleanup() { window_.reset(); }

  void liveCurveEqualsComputePlot() {
    Choice c;
    c.quantity = Quantity::Moment;
    c.coordinate = "knee_angle";
    c.fromDegrees = -90.0;
    c.toDegrees = 0.0;
    c.points = 61;
    c.muscles = {"BIFEMSH", "RF"};
    c.groups = {"knee_ext"};
    choose(c);
    expectLiveCurvesAreEngines(c.spec());
    // Three curves: two muscles and the group's sum, and the chart draws them.
    QCOMPARE(curves().size(), std::size_t{3});
    QCOMPARE(curves()[2].label, QStringLiteral("knee_ext"));
    int drawn = 0;
    QMetaObject::invokeMethod(plotMaker(), "chartCurveCount", Q_RETURN_ARG(int, drawn));
    QCOMPARE(drawn, 3);
    // x in degrees, both ends included.
    QCOMPARE(curves()[0].x.front(), -90.0);
    QCOMPARE(curves()[0].x.back(), 0.0);
    // The group's members instead of its sum.
    c.members = true;
    choose(c);
    expectLiveCurvesAreEngines(c.spec());
    QVERIFY(curves().size() > 3);
    // Moment arms about another coordinate (hip flexion for the biarticular RF).
    c.quantity = Quantity::MomentArm;
    c.members = false;
    choose(c);
    auto* about = child<QComboBox>("momentCoordinate");
    QVERIFY(about->isEnabled());
    about->setCurrentIndex(about->findText(QStringLiteral("hip_flexion")));
    PlotSpec hip = c.spec();
    hip.moment_coordinate = "hip_flexion";
    expectLiveCurvesAreEngines(hip);
    // The y axis says what and in which unit.
    QVERIFY2(child<QLabel>("readout")->text().contains(
                 QString::fromStdString(quantity_label(Quantity::MomentArm))),
             qPrintable(child<QLabel>("readout")->text()));
    // Lengths have no moment coordinate.
    c.quantity = Quantity::MuscleTendonLength;
    choose(c);
    QVERIFY(!about->isEnabled());
    expectLiveCurvesAreEngines(c.spec());
  }

  void chartIsDrawnInTheTool() {
    auto* chart = plotMaker()->findChild<QOpenGLWidget*>(QStringLiteral("chart"));
    QVERIFY(chart);
    Choice c;
    c.quantity = Quantity::Moment;
    c.coordinate = "knee_angle";
    c.fromDegrees = -90.0;
    c.toDegrees = 0.0;
    c.muscles = {"BIFEMSH"};
    choose(c);
    curves();
    QTest::qWait(100);
    // RECONSIM_PLOT_TEST_DUMP=DIR keeps the two frames, to look at.
    const QImage one = chart->grabFramebuffer();
    if (const char* dump = std::getenv("RECONSIM_PLOT_TEST_DUMP"))
      one.save(QString(dump) + "/one.png");
    c.muscles = {"BIFEMSH", "VASINT", "RF"};
    choose(c);
    curves();
    QTest::qWait(100);
    const QImage three = chart->grabFramebuffer();
    if (const char* dump = std::getenv("RECONSIM_PLOT_TEST_DUMP"))
      three.save(QString(dump) + "/three.png");
    QCOMPARE(three.size(), one.size());
    QSet<QRgb> colors;
    int changed = 0;
    for (int y = 0; y < three.height(); ++y) {
      for (int x = 0; x < three.width(); ++x) {
        colors.insert(three.pixel(x, y));
        changed += three.pixel(x, y) != one.pixel(x, y);
      }
    }
    QVERIFY2(colors.size() > 10, qPrintable(QString::number(colors.size())));
    QVERIFY2(changed > 200, qPrintable(QString::number(changed)));
  }

  void snapshotSurvivesEdits() {
    Choice c;
    c.quantity = Quantity::ActiveForce;
    c.coordinate = "ankle_angle";
    c.fromDegrees = -40.0;
    c.toDegrees = 30.0;
    c.points = 71;
    c.muscles = {"SOL"};
    choose(c);
    const std::vector<Curve> before = curves();
    QCOMPARE(before.size(), std::size_t{1});
    child<QLineEdit>("snapshotName")->setText(QStringLiteral("before"));
    QTest::mouseClick(child<QPushButton>("snapshot"), Qt::LeftButton);
    std::vector<Curve> kept = curves();
    QCOMPARE(kept.size(), std::size_t{2});
    QCOMPARE(kept[1].label, QStringLiteral("SOL (before)"));
    QVERIFY(kept[1].snapshot);
    QVERIFY(sameBits(kept[1].y, before[0].y));

    // Achilles lengthening: the live curve is the engine's new one; the snapshot stays.
    QVERIFY(session()->apply(ChangeTendonLength{"SOL", 0.01, LengthUnit::Metres}));
    const std::vector<Curve> after = curves();
    QCOMPARE(after.size(), std::size_t{2});
    QVERIFY(!sameBits(after[0].y, before[0].y));
    expectLiveCurvesAreEngines(c.spec());
    QVERIFY(sameBits(after[1].y, before[0].y));
    QVERIFY(sameBits(after[1].x, before[0].x));
    // A longer tendon shifts the peak of active force toward dorsiflexion (Figure 3.6).
    const auto peakAt = [](const Curve& curve) {
      return curve.x[std::max_element(curve.y.begin(), curve.y.end()) - curve.y.begin()];
    };
    QVERIFY2(peakAt(after[0]) > peakAt(before[0]),
             qPrintable(QStringLiteral("%1 %2").arg(peakAt(after[0])).arg(peakAt(before[0]))));

    // A knee function edit: the snapshot of an ankle plot stays as it is too.
    const Joint& knee = document_->model().joints[document_->model().find_joint("knee")];
    const int f = knee.dofs[kTx].terms.at(0).function;
    QVERIFY(f >= 0);
    const KinematicFunction& tx = document_->model().functions[f];
    const int k = static_cast<int>(tx.curve.size()) / 2;
    QVERIFY(
        session()->apply(MoveFunctionPoint{tx.name, k, tx.curve.x()[k], tx.curve.y()[k] + 0.002}));
    QVERIFY(sameBits(curves()[1].y, before[0].y));
    expectLiveCurvesAreEngines(c.spec());

    // Undo both: the live curve is back, bit for bit.
    document_->undoStack()->undo();
    document_->undoStack()->undo();
    const std::vector<Curve> undone = curves();
    QVERIFY(sameBits(undone[0].y, before[0].y));
    QVERIFY(sameBits(undone[1].y, before[0].y));

    // A second snapshot of the same name replaces the first; clearing removes both kinds.
    QVERIFY(session()->apply(ChangeTendonLength{"SOL", 0.02, LengthUnit::Metres}));
    QTest::mouseClick(child<QPushButton>("snapshot"), Qt::LeftButton);
    QCOMPARE(curves().size(), std::size_t{2});
    QVERIFY(!sameBits(curves()[1].y, before[0].y));
    QTest::mouseClick(child<QPushButton>("clearSnapshots"), Qt::LeftButton);
    QCOMPARE(curves().size(), std::size_t{1});
  }

  void followsPoseInOneUpdate() {
    // Gastrocnemius force over the ankle depends on the knee (Figures 4.8, 4.9).
    Choice c;
    c.quantity = Quantity::TendonForce;
    c.coordinate = "ankle_angle";
    c.fromDegrees = -40.0;
    c.toDegrees = 30.0;
    c.muscles = {"MEDGAS"};
    choose(c);
    const std::vector<Curve> extended = curves();
    const int knee = coordinate("knee_angle");
    const int ankle = coordinate("ankle_angle");

    // A burst of pose changes (a slider drag between two frames): one update.
    const int computed = computeCount();
    for (int degrees = -10; degrees >= -60; degrees -= 10) {
      session()->setCoordinate(knee, degrees_to_radians(degrees));
    }
    QTRY_COMPARE(computeCount(), computed + 1);
    QTest::qWait(50);
    QCOMPARE(computeCount(), computed + 1);
    const std::vector<Curve> flexed = curves();
    QVERIFY(!sameBits(flexed[0].y, extended[0].y));
    expectLiveCurvesAreEngines(c.spec());

    // Moving the plotted coordinate changes no curve: only the cursor moves.
    session()->setCoordinate(ankle, degrees_to_radians(12.5));
    QTRY_VERIFY(std::abs(cursorX() - 12.5) < 1e-9);
    QCOMPARE(computeCount(), computed + 1);
    QVERIFY(sameBits(curves()[0].y, flexed[0].y));
    // Outside the plotted range there is no cursor (it would stretch the axis).
    child<QDoubleSpinBox>("to")->setValue(10.0);
    curves();
    QVERIFY(std::isnan(cursorX()));
    child<QDoubleSpinBox>("to")->setValue(c.toDegrees);
    curves();
    QCOMPARE(cursorX(), 12.5);

    // The viewer's knee slider: the same session, so the plot follows it.
    auto* slider = window_->toolWidget(QStringLiteral("viewer"))
                       ->findChild<QSlider*>(QStringLiteral("slider.knee_angle"));
    QVERIFY(slider);
    slider->setSliderDown(true);
    slider->setValue(-200);  // tenths of a degree
    slider->setSliderDown(false);
    QTRY_VERIFY(!sameBits(curves()[0].y, flexed[0].y));
    expectLiveCurvesAreEngines(c.spec());
  }

  void cursorReadsCurves() {
    Choice c;
    c.quantity = Quantity::MomentArm;
    c.coordinate = "knee_angle";
    c.fromDegrees = -100.0;
    c.toDegrees = 0.0;
    c.points = 21;  // coarse: the readout must interpolate between samples
    c.muscles = {"BIFEMSH", "VASINT"};
    choose(c);
    QTest::qWait(100);  // drawn once, so the axes are laid out
    const std::vector<Curve> shown = curves();
    auto* chart = plotMaker()->findChild<QWidget*>(QStringLiteral("chart"));
    QVERIFY(chart);

    QPointF where;
    QMetaObject::invokeMethod(plotMaker(), "chartPosition", Q_RETURN_ARG(QPointF, where),
                              Q_ARG(double, -37.0));
    QVERIFY2(where.x() >= 0 && chart->rect().contains(where.toPoint()),
             qPrintable(QStringLiteral("%1 %2").arg(where.x()).arg(where.y())));
    QMouseEvent move(QEvent::MouseMove, where, Qt::NoButton, Qt::NoButton, Qt::NoModifier);
    QApplication::sendEvent(chart, &move);
    QVariantList values;
    QMetaObject::invokeMethod(plotMaker(), "readoutValues", Q_RETURN_ARG(QVariantList, values));
    QCOMPARE(values.size(), 3);
    const double x = values[0].toDouble();
    // Within a pixel or so of where the pointer is (100 degrees over some hundred pixels).
    QVERIFY2(std::abs(x + 37.0) < 1.0, qPrintable(QString::number(x)));
    for (int i = 0; i < 2; ++i) {
      // Linear between the two samples around x, as the chart draws the line.
      const std::vector<double>& cx = shown[i].x;
      const std::vector<double>& cy = shown[i].y;
      const std::size_t k = std::upper_bound(cx.begin(), cx.end(), x) - cx.begin();
      QVERIFY(k > 0 && k < cx.size());
      const double expected =
          cy[k - 1] + (cy[k] - cy[k - 1]) * (x - cx[k - 1]) / (cx[k] - cx[k - 1]);
      const double read = values[i + 1].toDouble();
      QVERIFY2(std::abs(read - expected) <= 1e-12 * std::max(1.0, std::abs(expected)),
               qPrintable(QStringLiteral("%1 %2").arg(read).arg(expected)));
      // Between the two samples' values.
      QVERIFY(read >= std::min(cy[k - 1], cy[k]) && read <= std::max(cy[k - 1], cy[k]));
    }
    const QString text = child<QLabel>("readout")->text();
    QVERIFY2(text.contains(QStringLiteral("BIFEMSH")) && text.contains(QStringLiteral("VASINT")) &&
                 text.contains(QStringLiteral("knee_angle")),
             qPrintable(text));

    // A click reads too; leaving the chart reads at the pose's knee angle again.
    const QPointF other = where + QPointF(30, 0);
    QTest::mouseClick(chart, Qt::LeftButton, Qt::NoModifier, other.toPoint());
    QMetaObject::invokeMethod(plotMaker(), "readoutValues", Q_RETURN_ARG(QVariantList, values));
    QVERIFY(values[0].toDouble() > x);
    QEvent leave(QEvent::Leave);
    QApplication::sendEvent(chart, &leave);
    QMetaObject::invokeMethod(plotMaker(), "readoutValues", Q_RETURN_ARG(QVariantList, values));
    const double cursor = cursorX();
    QCOMPARE(values[0].toDouble(), cursor);
    QCOMPARE(cursor, radians_to_degrees(session()->state().q[coordinate("knee_angle")]));
  }

  void exportsFiles() {
    Choice c;
    c.quantity = Quantity::Moment;
    c.coordinate = "ankle_angle";
    c.fromDegrees = -40.0;
    c.toDegrees = 30.0;
    c.points = 36;
    c.muscles = {"SOL", "TIBANT"};
    choose(c);
    QTest::mouseClick(child<QPushButton>("snapshot"), Qt::LeftButton);
    const std::vector<Curve> shown = curves();
    QCOMPARE(shown.size(), std::size_t{4});
    // The user's way in: the Export menu (each entry asks for a file name).
    for (const char* name : {"exportPng", "exportSvg", "exportPdf", "exportCsv"}) {
      QVERIFY2(plotMaker()->findChild<QAction*>(QLatin1String(name)), name);
    }
    const QString folder = testing::scratch().path() + QStringLiteral("/export");
    QVERIFY(QDir().mkpath(folder));
    auto exportTo = [&](const QString& name) {
      bool ok = false;
      QMetaObject::invokeMethod(plotMaker(), "exportTo", Q_RETURN_ARG(bool, ok),
                                Q_ARG(QString, folder + "/" + name));
      return ok;
    };
    QVERIFY2(exportTo(QStringLiteral("plot.png")), qPrintable(message()));
    QVERIFY2(exportTo(QStringLiteral("plot.svg")), qPrintable(message()));
    QVERIFY2(exportTo(QStringLiteral("plot.pdf")), qPrintable(message()));
    QVERIFY2(exportTo(QStringLiteral("plot.csv")), qPrintable(message()));

    const QByteArray png = readAll(folder + "/plot.png");
    QVERIFY(png.startsWith("\x89PNG\r\n\x1a\n"));
    const QImage image = QImage::fromData(png, "PNG");
    QVERIFY(image.width() >= 800 && image.height() >= 600);
    QSet<QRgb> colors;  // a drawn chart, not a blank picture
    for (int y = 0; y < image.height(); y += 5) {
      for (int x = 0; x < image.width(); x += 5) colors.insert(image.pixel(x, y));
    }
    QVERIFY2(colors.size() > 5, qPrintable(QString::number(colors.size())));
    const QByteArray svg = readAll(folder + "/plot.svg");
    QVERIFY(svg.size() > 0 && svg.contains("<svg"));
    const QByteArray pdf = readAll(folder + "/plot.pdf");
    QVERIFY(pdf.size() > 0 && pdf.startsWith("%PDF-"));

    // The CSV: a header naming the curves, then x and each curve's y, read back exactly.
    const QList<QByteArray> lines = readAll(folder + "/plot.csv").trimmed().split('\n');
    QCOMPARE(lines.size(), 1 + c.points);
    for (const Curve& curve : shown) QVERIFY2(lines[0].contains(curve.label.toUtf8()), lines[0]);
    for (int row = 0; row < c.points; ++row) {
      const QList<QByteArray> cells = lines[row + 1].trimmed().split(',');
      QCOMPARE(cells.size(), 1 + static_cast<int>(shown.size()));
      QCOMPARE(std::strtod(cells[0].constData(), nullptr), shown[0].x[row]);
      for (std::size_t i = 0; i < shown.size(); ++i) {
        const double y = std::strtod(cells[1 + static_cast<int>(i)].constData(), nullptr);
        QVERIFY2(y == shown[i].y[row], cells[1 + static_cast<int>(i)].constData());
      }
    }

    // A file that cannot be written, a format there is none of: a message, no file.
    QVERIFY(!exportTo(QStringLiteral("no/such/folder/plot.png")));
    QVERIFY2(message().contains(QStringLiteral("no/such/folder/plot.png")), qPrintable(message()));
    QVERIFY(!exportTo(QStringLiteral("plot.txt")));
    QVERIFY(message().contains(QStringLiteral("plot.txt")));
    QVERIFY(!QFile::exists(folder + QStringLiteral("/plot.txt")));
  }

  void removedMuscleIsDroppedAndComesBack() {
    Choice c;
    c.quantity = Quantity::Moment;
    c.coordinate = "knee_angle";
    c.fromDegrees = -90.0;
    c.toDegrees = 0.0;
    c.muscles = {"SEMITEN", "GRA"};
    c.groups = {"knee_bend"};
    choose(c);
    QCOMPARE(curves().size(), std::size_t{3});
    QTest::mouseClick(child<QPushButton>("snapshot"), Qt::LeftButton);
    QVERIFY(session()->apply(RemoveMuscle{"GRA"}));
    std::vector<Curve> shown = curves();
    QVERIFY(message().contains(QStringLiteral("GRA")));
    Choice without = c;
    without.muscles = {"SEMITEN"};
    expectLiveCurvesAreEngines(without.spec());  // the group's sum without GRA too
    QVERIFY(std::any_of(shown.begin(), shown.end(),
                        [](const Curve& k) { return k.label == QStringLiteral("GRA (before)"); }));
    QVERIFY(child<QListWidget>("muscles")
                ->findItems(QStringLiteral("GRA"), Qt::MatchExactly)
                .isEmpty());
    // Undo puts the muscle back, and into the plot.
    document_->undoStack()->undo();
    expectLiveCurvesAreEngines(c.spec());
    QVERIFY(message().contains(QStringLiteral("back")));
    // With every chosen muscle removed the group's sum is left, still the engine's.
    QVERIFY(session()->apply(RemoveMuscle{"SEMITEN"}));
    QVERIFY(session()->apply(RemoveMuscle{"GRA"}));
    Choice groupOnly = c;
    groupOnly.muscles.clear();
    expectLiveCurvesAreEngines(groupOnly.spec());
  }

  void modelClosedAndReopened() {
    Choice c;
    c.quantity = Quantity::FiberLength;
    c.coordinate = "hip_flexion";
    c.fromDegrees = -10.0;
    c.toDegrees = 90.0;
    c.muscles = {"GMAX2"};
    choose(c);
    QTest::mouseClick(child<QPushButton>("snapshot"), Qt::LeftButton);
    QCOMPARE(curves().size(), std::size_t{2});
    QVERIFY(window_->closeDocument(document_));
    QVERIFY(!session()->hasModel());
    // No model: the live curves go, the snapshot stays.
    std::vector<Curve> shown = curves();
    QCOMPARE(shown.size(), std::size_t{1});
    QVERIFY(shown[0].snapshot);
    document_ = window_->openModel(kModel);
    QVERIFY(document_);
    expectLiveCurvesAreEngines(c.spec());  // the same choices on the new model
    QCOMPARE(curves().size(), std::size_t{2});
  }
};

int main(int argc, char** argv) {
  PlotMakerTest tests;
  return testing::runTests(tests, argc, argv);
}

#include "PlotMakerTest.moc"
