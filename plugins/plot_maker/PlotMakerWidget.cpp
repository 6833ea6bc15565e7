#include "PlotMakerWidget.h"

#include <QVTKOpenGLNativeWidget.h>

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QPushButton>
#include <QScrollArea>
#include <QSplitter>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <exception>
#include <limits>

#include "CurveReadout.h"
#include "PlotChartView.h"
#include "PlotSpecPanel.h"
#include "reconsim/model/Units.h"
#include "reconsim/sdk/ModelSession.h"
#include "reconsim/render/PlotFiles.h"

namespace reconsim::plot_maker {

namespace {
const QString kToolId = QStringLiteral("plot_maker");
// Exported pictures are at least this big (pixels; points for PDF), else the
// chart's size on the screen.
constexpr int kMinExportWidth = 800;
constexpr int kMinExportHeight = 600;
constexpr int kMaxExportSide = 4096;

QVariantList toList(const std::vector<double>& values) {
  QVariantList list;
  list.reserve(static_cast<int>(values.size()));
  for (double v : values) list.append(v);
  return list;
}
}  // namespace

PlotMakerWidget::PlotMakerWidget(sdk::ModelSession* session, QWidget* parent)
    : QWidget(parent), session_(session) {
  setObjectName(QStringLiteral("plotMaker"));
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  auto* splitter = new QSplitter(Qt::Horizontal, this);
  layout->addWidget(splitter);
  splitter->addWidget(buildSpecPanel(splitter));
  splitter->addWidget(buildChartColumn(splitter));
  splitter->setStretchFactor(0, 0);
  splitter->setStretchFactor(1, 1);
  splitter->setSizes({240, 620});

  connectPanelAndChart();
  connectSession();
  rebuildChoices();
  schedule(true);
}

// What to plot (PlotSpecPanel), scrolled, so the dock can be low.
QWidget* PlotMakerWidget::buildSpecPanel(QWidget* splitter) {
  auto* scroll = new QScrollArea(splitter);
  panel_ = new PlotSpecPanel(scroll);
  scroll->setWidget(panel_);
  scroll->setWidgetResizable(true);
  scroll->setMinimumWidth(150);
  return scroll;
}

// The chart, its readout and notice line, and the buttons under them.
QWidget* PlotMakerWidget::buildChartColumn(QWidget* splitter) {
  auto* right = new QWidget(splitter);
  auto* column = new QVBoxLayout(right);
  column->setContentsMargins(0, 0, 0, 0);
  chartView_ = new PlotChartView(right);
  column->addWidget(chartView_, 1);
  readout_ = new QLabel(right);
  readout_->setObjectName(QStringLiteral("readout"));
  readout_->setWordWrap(true);
  readout_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  readout_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
  // Three lines, whatever the text: the chart must not change size as the pointer
  // moves (the whole text is also the label's tooltip).
  readout_->setFixedHeight(readout_->fontMetrics().lineSpacing() * 3 + 4);
  column->addWidget(readout_);
  message_ = new QLabel(right);
  message_->setObjectName(QStringLiteral("message"));
  message_->setWordWrap(true);
  message_->setStyleSheet(QStringLiteral("color: #a04000;"));
  message_->hide();
  column->addWidget(message_);
  column->addLayout(buildSnapshotBar(right));
  return right;
}

// The snapshot's name, Snapshot, Clear and Export.
QLayout* PlotMakerWidget::buildSnapshotBar(QWidget* right) {
  auto* buttons = new QHBoxLayout;
  snapshotName_ = new QLineEdit(QStringLiteral("before"), right);
  snapshotName_->setObjectName(QStringLiteral("snapshotName"));
  snapshotName_->setToolTip(tr("The name the snapshot's curves are labelled with"));
  snapshotName_->setMaximumWidth(110);
  buttons->addWidget(snapshotName_);
  auto addButton = [&](const QString& name, const QString& text, const QString& tip) {
    auto* button = new QPushButton(text, right);
    button->setObjectName(name);
    button->setToolTip(tip);
    buttons->addWidget(button);
    return button;
  };
  QPushButton* snapshot = addButton(QStringLiteral("snapshot"), tr("Snapshot"),
                                    tr("Keep the current curves (e.g. before an edit)"));
  QPushButton* clear = addButton(QStringLiteral("clearSnapshots"), tr("Clear"),
                                 tr("Remove the kept curves (snapshots)"));
  buttons->addStretch(1);
  buttons->addWidget(buildExportButton(right));
  connect(snapshot, &QPushButton::clicked, this, [this] { takeSnapshot(snapshotName_->text()); });
  connect(clear, &QPushButton::clicked, this, &PlotMakerWidget::clearSnapshots);
  return buttons;
}

// One button with a menu of formats keeps the dock narrow beside the viewer.
QToolButton* PlotMakerWidget::buildExportButton(QWidget* right) {
  auto* exportButton = new QToolButton(right);
  exportButton->setObjectName(QStringLiteral("export"));
  exportButton->setText(tr("Export"));
  exportButton->setToolTip(tr("Write the plot to a file: PNG, SVG, PDF or CSV"));
  exportButton->setPopupMode(QToolButton::InstantPopup);
  auto* exportMenu = new QMenu(exportButton);
  exportButton->setMenu(exportMenu);
  struct Format {
    const char* name;
    const char* label;
    const char* extension;
    const char* filter;
  };
  static const Format kFormats[] = {
      {"exportPng", "PNG image...", ".png", "PNG images (*.png)"},
      {"exportSvg", "SVG drawing...", ".svg", "SVG drawings (*.svg)"},
      {"exportPdf", "PDF document...", ".pdf", "PDF documents (*.pdf)"},
      {"exportCsv", "CSV table...", ".csv", "Comma-separated values (*.csv)"},
  };
  for (const Format& f : kFormats) {
    QAction* action = exportMenu->addAction(tr(f.label));
    action->setObjectName(QLatin1String(f.name));
    const QString extension = QLatin1String(f.extension);
    const QString filter = tr(f.filter);
    connect(action, &QAction::triggered, this,
            [this, extension, filter] { exportWithDialog(extension, filter); });
  }
  return exportButton;
}

void PlotMakerWidget::connectPanelAndChart() {
  connect(panel_, &PlotSpecPanel::specChanged, this, [this] {
    specChanged_ = true;
    notice_.clear();  // the user has seen it and chosen anew
    schedule(true);
  });
  connect(chartView_, &PlotChartView::hovered, this, [this](double x) {
    hoverX_ = x;
    showReadout();
  });
  connect(chartView_, &PlotChartView::clicked, this, [this](double x) {
    hoverX_ = x;
    showReadout();
  });
  connect(chartView_, &PlotChartView::left, this, [this] {
    hoverX_.reset();
    showReadout();
  });
}

void PlotMakerWidget::connectSession() {
  refreshTimer_.setSingleShot(true);
  refreshTimer_.setInterval(0);
  connect(&refreshTimer_, &QTimer::timeout, this, &PlotMakerWidget::refresh);
  connect(session_, &sdk::ModelSession::modelChanged, this, &PlotMakerWidget::onModelChanged);
  connect(session_, &sdk::ModelSession::poseChanged, this, [this] { schedule(false); });
  connect(session_, &sdk::ModelSession::modelClosed, this, [this] {
    rebuildChoices();
    schedule(true);
  });
}

PlotMakerWidget::~PlotMakerWidget() = default;

void PlotMakerWidget::onModelChanged(const sdk::ModelChange& change) {
  using Kind = sdk::ModelChange::Kind;
  // Muscles may be gone (or back) after these; any other edit keeps the names.
  if (change.kind == Kind::Everything || change.kind == Kind::MuscleList) rebuildChoices();
  schedule(true);
}

void PlotMakerWidget::rebuildChoices() {
  const QStringList notes = panel_->rebuild(session_->hasModel() ? &session_->model() : nullptr);
  notice_ = notes.join(QLatin1Char('\n'));
  specChanged_ = true;
  showMessage();
}

void PlotMakerWidget::schedule(bool recompute) {
  if (recompute) modelEdited_ = true;
  if (!refreshTimer_.isActive()) refreshTimer_.start();
}

void PlotMakerWidget::updateNow() {
  if (refreshTimer_.isActive()) refresh();
}

bool PlotMakerWidget::onlyPlottedCoordinateMoved() const {
  const std::vector<double>& q = session_->state().q;
  if (computedPose_.size() != q.size()) return false;
  const int plotted = session_->model().find_coordinate(plot_.spec().coordinate);
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (static_cast<int>(i) != plotted && q[i] != computedPose_[i]) return false;
  }
  return true;
}

std::optional<double> PlotMakerWidget::poseValueOfPlottedCoordinate() const {
  if (!session_->hasModel()) return std::nullopt;
  const Model& model = session_->model();
  const int c = model.find_coordinate(plot_.spec().coordinate);
  if (c < 0 || c >= static_cast<int>(session_->state().q.size())) return std::nullopt;
  const double q = session_->state().q[c];
  // Outside the plotted range the cursor would only stretch the x axis.
  if (q < plot_.spec().from || q > plot_.spec().to) return std::nullopt;
  return coordinate_to_user(model.coordinates[c], q);
}

void PlotMakerWidget::refresh() {
  refreshTimer_.stop();
  render::PlotChart& chart = chartView_->chart();
  if (!session_->hasModel()) {
    // Snapshots stay (they may be compared with the next model); live curves go.
    plot_.set_spec(plot_.spec());
    specChanged_ = modelEdited_ = true;
    computedPose_.clear();
    cursor_.reset();
    error_.clear();
    chart.set_data(plot_.data());
  } else {
    const Model& model = session_->model();
    const State& pose = session_->state();
    if (specChanged_) {
      plot_.set_spec(panel_->spec());
      specChanged_ = false;
      modelEdited_ = true;
    }
    if (modelEdited_ || !onlyPlottedCoordinateMoved()) {
      modelEdited_ = false;
      try {
        plot_.update(model, pose);
        error_.clear();
      } catch (const std::exception& e) {
        // No stale curves: the live ones go until the plot can be made again.
        plot_.set_spec(plot_.spec());
        error_ = QString::fromUtf8(e.what());
      }
      computedPose_ = pose.q;
      ++computeCount_;
      chart.set_data(plot_.data());
    }
    cursor_ = poseValueOfPlottedCoordinate();
  }
  chart.set_cursor(cursor_);
  chartView_->render();
  showReadout();
  showMessage();
  emit plotUpdated();
}

void PlotMakerWidget::showReadout() {
  const std::optional<double> x = hoverX_ ? hoverX_ : cursor_;
  if (!x || plot_.data().curves.empty()) {
    readout_->clear();
    return;
  }
  const QString text = QString::fromStdString(format_readout(plot_.data(), *x));
  readout_->setText(text);
  readout_->setToolTip(text);
}

void PlotMakerWidget::showMessage() {
  QStringList lines;
  for (const QString& m : {notice_, error_}) {
    if (!m.isEmpty()) lines << m;
  }
  message_->setText(lines.join(QLatin1Char('\n')));
  message_->setVisible(!lines.isEmpty());
}

QString PlotMakerWidget::message() const {
  return message_->text();
}

QVariantList PlotMakerWidget::curves() {
  updateNow();
  QVariantList list;
  for (const PlotCurve& curve : plot_.data().curves) {
    QVariantMap map;
    map.insert(QStringLiteral("label"), QString::fromStdString(curve.label));
    map.insert(QStringLiteral("x"), toList(curve.x));
    map.insert(QStringLiteral("y"), toList(curve.y));
    map.insert(QStringLiteral("snapshot"), curve.snapshot);
    list.append(map);
  }
  return list;
}

int PlotMakerWidget::chartCurveCount() const {
  return chartView_->chart().curve_count();
}

double PlotMakerWidget::cursorX() const {
  return cursor_ ? *cursor_ : std::numeric_limits<double>::quiet_NaN();
}

QVariantList PlotMakerWidget::readoutValues() const {
  const std::optional<double> x = hoverX_ ? hoverX_ : cursor_;
  QVariantList values;
  if (!x) return values;
  values.append(*x);
  for (const CurveReading& reading : read_curves(plot_.data(), *x)) {
    values.append(reading.y ? *reading.y : std::numeric_limits<double>::quiet_NaN());
  }
  return values;
}

QPointF PlotMakerWidget::chartPosition(double x) const {
  const std::optional<QPointF> p = chartView_->positionOf(x);
  return p ? *p : QPointF(-1, -1);
}

bool PlotMakerWidget::takeSnapshot(const QString& name) {
  updateNow();
  if (plot_.live_curve_count() == 0) {
    error_ = tr("There are no curves to keep: choose what to plot first");
    showMessage();
    return false;
  }
  const QString trimmed = name.trimmed();
  plot_.snapshot(trimmed.isEmpty() ? std::string("snapshot") : trimmed.toStdString());
  chartView_->chart().set_data(plot_.data());
  chartView_->render();
  showReadout();
  emit plotUpdated();
  return true;
}

void PlotMakerWidget::clearSnapshots() {
  updateNow();
  plot_.clear_snapshots();
  chartView_->chart().set_data(plot_.data());
  chartView_->render();
  showReadout();
  emit plotUpdated();
}

bool PlotMakerWidget::exportTo(const QString& path) {
  updateNow();
  const QSize shown = chartView_->view()->size() * chartView_->view()->devicePixelRatioF();
  render::PlotFileOptions options;
  options.path = path.toStdString();
  options.width = std::clamp(shown.width(), kMinExportWidth, kMaxExportSide);
  options.height = std::clamp(shown.height(), kMinExportHeight, kMaxExportSide);
  try {
    render::write_plot(plot_.data(), options);
  } catch (const std::exception& e) {
    error_ = tr("Could not export %1: %2").arg(path, QString::fromUtf8(e.what()));
    showMessage();
    return false;
  }
  return true;
}

void PlotMakerWidget::exportWithDialog(const QString& extension, const QString& filter) {
  const QString folder = exportFolder_.isEmpty() ? QDir::homePath() : exportFolder_;
  QString file = QFileDialog::getSaveFileName(this, tr("Export plot"),
                                              folder + QStringLiteral("/plot") + extension, filter);
  if (file.isEmpty()) return;
  if (QFileInfo(file).suffix().isEmpty()) file += extension;
  exportFolder_ = QFileInfo(file).absolutePath();
  if (!exportTo(file)) session_->reportProblem(kToolId, error_);
}

}  // namespace reconsim::plot_maker
