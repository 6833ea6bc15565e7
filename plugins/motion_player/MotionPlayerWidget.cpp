#include "MotionPlayerWidget.h"

#include <QCheckBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFontDatabase>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QMainWindow>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QStringList>
#include <QVBoxLayout>
#include <exception>

#include "reconsim/sdk/ModelChange.h"
#include "reconsim/sdk/ModelSession.h"

namespace reconsim::motion_player {

namespace {
constexpr int kTickMs = 33;  // ~30 Hz: smooth enough, and leaves the viewer time to draw
constexpr double kNanosecondsPerSecond = 1e9;
constexpr int kMappingLinesShown = 4;
const char* const kErrorStyle = "color: #b00020";

QString joined(const std::vector<std::string>& names) {
  QStringList list;
  for (const std::string& n : names) list << QString::fromStdString(n);
  return list.join(QStringLiteral(", "));
}
}  // namespace

MotionPlayerWidget::MotionPlayerWidget(sdk::ModelSession* session, QWidget* parent)
    : QWidget(parent), session_(session) {
  setObjectName(QStringLiteral("motionPlayer"));
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(buildMotionBar());
  layout->addLayout(buildTransport());
  layout->addLayout(buildPlayOptions());
  // Hidden until asked for (or until the mapping does not bind): the transport bar stays
  // small beside the viewer.
  QWidget* mapping = buildMappingPanel();
  status_ = new QLabel(this);
  status_->setObjectName(QStringLiteral("status"));
  status_->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(status_);
  layout->addWidget(mapping, 1);
  mapping->setVisible(false);
  layout->addStretch(0);

  connectControls();
  connectSession();
  showMotion();
}

// Open, the motion's name, and the button that shows the mapping.
QLayout* MotionPlayerWidget::buildMotionBar() {
  auto* top = new QHBoxLayout;
  openButton_ = new QPushButton(tr("Open motion..."), this);
  openButton_->setObjectName(QStringLiteral("openMotion"));
  openButton_->setToolTip(tr("An OpenSim or SIMM motion (.mot, .sto)"));
  top->addWidget(openButton_);
  motionLabel_ = new QLabel(tr("No motion"), this);
  motionLabel_->setObjectName(QStringLiteral("motionName"));
  top->addWidget(motionLabel_, 1);
  mappingButton_ = new QPushButton(tr("Mapping"), this);
  mappingButton_->setObjectName(QStringLiteral("showMapping"));
  mappingButton_->setCheckable(true);
  mappingButton_->setToolTip(tr("Show how the motion's columns drive the model's coordinates"));
  top->addWidget(mappingButton_);
  return top;
}

// Play/Pause and the time slider.
QLayout* MotionPlayerWidget::buildTransport() {
  auto* transport = new QHBoxLayout;
  playButton_ = new QPushButton(tr("Play"), this);
  playButton_->setObjectName(QStringLiteral("playPause"));
  transport->addWidget(playButton_);
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setObjectName(QStringLiteral("timeSlider"));
  slider_->setToolTip(tr("Drag to scrub through the motion's frames"));
  transport->addWidget(slider_, 1);
  return transport;
}

// The frame and time, the speed and Loop.
QLayout* MotionPlayerWidget::buildPlayOptions() {
  auto* options = new QHBoxLayout;
  timeLabel_ = new QLabel(this);
  timeLabel_->setObjectName(QStringLiteral("timeLabel"));
  options->addWidget(timeLabel_, 1);
  options->addWidget(new QLabel(tr("Speed"), this));
  speedBox_ = new QDoubleSpinBox(this);
  speedBox_->setObjectName(QStringLiteral("speed"));
  speedBox_->setRange(MotionPlayback::kMinSpeed, MotionPlayback::kMaxSpeed);
  speedBox_->setSingleStep(0.1);
  speedBox_->setDecimals(2);
  speedBox_->setSuffix(QStringLiteral(" x"));
  speedBox_->setValue(playback_.speed());
  options->addWidget(speedBox_);
  loopBox_ = new QCheckBox(tr("Loop"), this);
  loopBox_->setObjectName(QStringLiteral("loop"));
  loopBox_->setChecked(playback_.loop());
  options->addWidget(loopBox_);
  return options;
}

// The mapping as text, its buttons and its error line.
QWidget* MotionPlayerWidget::buildMappingPanel() {
  mappingPanel_ = new QGroupBox(tr("Motion columns -> model coordinates"), this);
  mappingPanel_->setObjectName(QStringLiteral("mappingPanel"));
  auto* mapping = mappingPanel_;
  auto* mappingLayout = new QVBoxLayout(mapping);
  mappingEdit_ = new QPlainTextEdit(mapping);
  mappingEdit_->setObjectName(QStringLiteral("mappingText"));
  mappingEdit_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  mappingEdit_->setLineWrapMode(QPlainTextEdit::NoWrap);
  // A few entries visible at once: the mapping is read as much as it is typed.
  mappingEdit_->setMinimumHeight(kMappingLinesShown * mappingEdit_->fontMetrics().lineSpacing());
  mappingEdit_->setToolTip(
      tr("One entry a line: COLUMN -> COORDINATE [scale S] [offset DEGREES] [optional], "
         "COLUMN -> ignore, identity on|off; # starts a remark"));
  mappingLayout->addWidget(mappingEdit_, 1);
  auto* mappingButtons = new QHBoxLayout;
  applyMappingButton_ = new QPushButton(tr("Apply mapping"), mapping);
  applyMappingButton_->setObjectName(QStringLiteral("applyMapping"));
  mappingButtons->addWidget(applyMappingButton_);
  defaultMappingButton_ = new QPushButton(tr("Default"), mapping);
  defaultMappingButton_->setObjectName(QStringLiteral("defaultMapping"));
  defaultMappingButton_->setToolTip(tr("Back to the mapping the motion was opened with"));
  mappingButtons->addWidget(defaultMappingButton_);
  loadMappingButton_ = new QPushButton(tr("Load..."), mapping);
  loadMappingButton_->setObjectName(QStringLiteral("loadMapping"));
  mappingButtons->addWidget(loadMappingButton_);
  mappingButtons->addStretch(1);
  mappingLayout->addLayout(mappingButtons);
  mappingError_ = new QLabel(mapping);
  mappingError_->setObjectName(QStringLiteral("mappingError"));
  mappingError_->setWordWrap(true);
  mappingError_->setStyleSheet(QLatin1String(kErrorStyle));
  mappingError_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  mappingLayout->addWidget(mappingError_);
  return mapping;
}

void MotionPlayerWidget::connectControls() {
  timer_.setInterval(kTickMs);
  timer_.setTimerType(Qt::PreciseTimer);
  connect(&timer_, &QTimer::timeout, this, &MotionPlayerWidget::tick);
  connect(openButton_, &QPushButton::clicked, this, &MotionPlayerWidget::chooseMotion);
  connect(playButton_, &QPushButton::clicked, this, [this] { isPlaying() ? pause() : play(); });
  connect(slider_, &QSlider::valueChanged, this, &MotionPlayerWidget::scrubTo);
  connect(speedBox_, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
          [this](double speed) { playback_.setSpeed(speed); });
  connect(loopBox_, &QCheckBox::toggled, this, [this](bool on) { playback_.setLoop(on); });
  connect(applyMappingButton_, &QPushButton::clicked, this,
          [this] { applyMapping(mappingEdit_->toPlainText()); });
  connect(defaultMappingButton_, &QPushButton::clicked, this, [this] {
    if (!playback_.hasMotion() || !session_->hasModel()) return;
    const QString text = QString::fromStdString(
        MotionPlayback::defaultMappingText(session_->model(), playback_.motion()));
    mappingEdit_->setPlainText(text);
    applyMapping(text);
  });
  connect(loadMappingButton_, &QPushButton::clicked, this, &MotionPlayerWidget::loadMappingFile);
  connect(mappingButton_, &QPushButton::toggled, this, &MotionPlayerWidget::showMappingPanel);
}

void MotionPlayerWidget::connectSession() {
  connect(session_, &sdk::ModelSession::modelChanged, this, &MotionPlayerWidget::onModelChanged);
  connect(session_, &sdk::ModelSession::modelClosed, this, [this] {
    if (session_->hasModel()) return;
    pause();
    showMotion();
  });
}

bool MotionPlayerWidget::openMotion(const QString& path) {
  if (!session_->hasModel()) {
    showError(status_, tr("Open a model first: a motion plays through a model."));
    return false;
  }
  pause();
  try {
    playback_.open(path.toStdString(), session_->model());
  } catch (const std::exception& e) {
    // The previous motion, if any, is still there and still plays.
    showError(status_, QString::fromUtf8(e.what()));
    return false;
  }
  mappingEdit_->setPlainText(QString::fromStdString(playback_.mappingText()));
  if (playback_.bound()) {
    mappingError_->clear();
  } else {
    showError(mappingError_, QString::fromStdString(playback_.bindError()));
  }
  showMotion();
  applyPose();
  showTime();
  showStatus();
  return true;
}

bool MotionPlayerWidget::applyMapping(const QString& text) {
  if (!playback_.hasMotion() || !session_->hasModel()) {
    showError(mappingError_, tr("Open a motion first."));
    return false;
  }
  try {
    playback_.setMappingText(text.toStdString(), session_->model());
  } catch (const std::exception& e) {
    showError(mappingError_, QString::fromUtf8(e.what()));
    return false;
  }
  mappingError_->clear();
  showMotion();
  applyPose();
  showStatus();
  return true;
}

void MotionPlayerWidget::chooseMotion() {
  const QString path = QFileDialog::getOpenFileName(
      this, tr("Open motion"), QString(), tr("Motions (*.mot *.sto);;All files (*)"));
  if (!path.isEmpty()) openMotion(path);
}

void MotionPlayerWidget::loadMappingFile() {
  if (!playback_.hasMotion()) {
    showError(mappingError_, tr("Open a motion first."));
    return;
  }
  const QString path = QFileDialog::getOpenFileName(this, tr("Load coordinate mapping"),
                                                    QString(), tr("All files (*)"));
  if (path.isEmpty()) return;
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) {
    showError(mappingError_, tr("%1: cannot read the file: %2").arg(path, file.errorString()));
    return;
  }
  const QString text = QString::fromUtf8(file.readAll());
  mappingEdit_->setPlainText(text);
  try {
    playback_.setMappingText(text.toStdString(), session_->model(), path.toStdString());
  } catch (const std::exception& e) {
    showError(mappingError_, QString::fromUtf8(e.what()));
    return;
  }
  mappingError_->clear();
  showMotion();
  applyPose();
  showStatus();
}

void MotionPlayerWidget::play() {
  if (isPlaying() || !playback_.hasMotion() || !playback_.bound() || !session_->hasModel()) {
    return;
  }
  // Play at the end of a motion that does not loop starts it again, as players do.
  if (!playback_.loop() && playback_.time() >= playback_.endTime()) {
    playback_.seek(playback_.startTime());
  }
  clock_.start();
  timer_.start();
  playButton_->setText(tr("Pause"));
}

void MotionPlayerWidget::pause() {
  if (timer_.isActive()) {
    timer_.stop();
    // The motion stops where the clock is now, not at the last tick (which may be long
    // ago when drawing the pose is slow).
    step();
  }
  playButton_->setText(tr("Play"));
}

void MotionPlayerWidget::tick() {
  if (!step()) pause();
}

bool MotionPlayerWidget::step() {
  // The wall-clock time since the last tick, not the timer's interval: a tick that comes
  // late (the viewer drawing) still moves the motion by the time that really passed.
  const double seconds = static_cast<double>(clock_.nsecsElapsed()) / kNanosecondsPerSecond;
  clock_.restart();
  try {
    const bool more = playback_.advance(seconds);
    applyPose();
    showTime();
    return more;
  } catch (const std::exception& e) {
    // Never out of a timer slot: the player stops and says why.
    timer_.stop();
    showError(status_, QString::fromUtf8(e.what()));
    return false;
  }
}

void MotionPlayerWidget::scrubTo(int frame) {
  if (!playback_.hasMotion() || frame < 0) return;
  playback_.seekFrame(static_cast<std::size_t>(frame));
  applyPose();
  showTime();
}

void MotionPlayerWidget::onModelChanged(const sdk::ModelChange& change) {
  using Kind = sdk::ModelChange::Kind;
  // Another model (or document), or a coordinate's range: the columns are bound again
  // (indices, degrees or metres, what is clamped). Muscles and joints change nothing here.
  if (change.kind == Kind::Everything || change.kind == Kind::Coordinate) rebind();
}

void MotionPlayerWidget::rebind() {
  if (!playback_.hasMotion() || !session_->hasModel()) {
    showMotion();
    return;
  }
  if (playback_.rebind(session_->model())) {
    mappingError_->clear();
  } else {
    pause();
    showError(mappingError_, tr("The mapping no longer fits the model: %1")
                                 .arg(QString::fromStdString(playback_.bindError())));
  }
  showMotion();
  showStatus();
}

void MotionPlayerWidget::applyPose() {
  if (!session_->hasModel()) return;
  std::vector<std::pair<int, double>> changed;
  for (const auto& [coordinate, value] : playback_.pose(session_->model(), session_->state())) {
    // Unchanged coordinates are not set: every call evaluates the pose.
    if (session_->state().q[coordinate] != value) changed.emplace_back(coordinate, value);
  }
  if (changed.empty()) return;
  {
    // One frame is one pose change for the tools: the SDK sets one coordinate at a time,
    // and each poseChanged() redraws the viewer and refreshes every tool (seven times a
    // frame for a walk, far slower than the frame rate). So the session is silent for all
    // but the last coordinate; the tools then read the whole new pose at once.
    const QSignalBlocker quiet(session_);
    for (std::size_t i = 0; i + 1 < changed.size(); ++i) {
      session_->setCoordinate(changed[i].first, changed[i].second);
    }
  }
  session_->setCoordinate(changed.back().first, changed.back().second);
}

void MotionPlayerWidget::showMotion() {
  const bool model = session_->hasModel();
  const bool motion = playback_.hasMotion();
  const bool playable = model && motion && playback_.bound();
  openButton_->setEnabled(model);
  playButton_->setEnabled(playable);
  slider_->setEnabled(playable);
  applyMappingButton_->setEnabled(model && motion);
  defaultMappingButton_->setEnabled(model && motion);
  loadMappingButton_->setEnabled(model && motion);
  motionLabel_->setText(motion ? QFileInfo(QString::fromStdString(playback_.motionName()))
                                     .fileName()
                               : tr("No motion"));
  {
    const QSignalBlocker block(slider_);
    slider_->setRange(0, motion ? static_cast<int>(playback_.motion().frame_count()) - 1 : 0);
  }
  showTime();
}

void MotionPlayerWidget::showTime() {
  if (!playback_.hasMotion()) {
    timeLabel_->setText(tr("frame -, time -"));
    return;
  }
  const int frame = currentFrame();
  {
    const QSignalBlocker block(slider_);  // showing the play head is not a scrub
    slider_->setValue(frame);
  }
  timeLabel_->setText(tr("frame %1 / %2, %3 s")
                          .arg(frame + 1)
                          .arg(playback_.motion().frame_count())
                          .arg(playback_.time(), 0, 'f', 3));
}

void MotionPlayerWidget::showStatus() {
  status_->setStyleSheet(QString());
  if (!playback_.hasMotion()) {
    status_->clear();
    return;
  }
  const Motion& motion = playback_.motion();
  QStringList lines;
  lines << tr("%1 frames, %2 to %3 s")
               .arg(motion.frame_count())
               .arg(playback_.startTime())
               .arg(playback_.endTime());
  if (!playback_.bound()) {
    lines << tr("Drives nothing until the mapping applies.");
    status_->setText(lines.join(QStringLiteral("; ")));
    return;
  }
  const ResolvedMapping& r = playback_.resolved();
  lines << tr("drives %1 coordinates").arg(r.maps.size());
  if (!r.unused.empty()) lines << tr("%1 columns unused").arg(r.unused.size());
  QString text = lines.join(QStringLiteral("; ")) + QLatin1Char('.');
  if (!r.locked.empty()) {
    text += tr(" Onto locked coordinates, not driven: %1.").arg(joined(r.locked));
  }
  if (!r.skipped.empty()) {
    text += tr(" Optional columns absent: %1.").arg(joined(r.skipped));
  }
  if (!playback_.clamped().empty()) {
    QStringList clamped;
    for (const ClampedCoordinate& c : playback_.clamped()) {
      clamped << tr("%1 (%2 of %3 frames)")
                     .arg(QString::fromStdString(c.coordinate))
                     .arg(c.frames)
                     .arg(motion.frame_count());
    }
    text += tr(" Clamped to their ranges: %1.").arg(clamped.join(QStringLiteral(", ")));
  }
  status_->setText(text);
}

void MotionPlayerWidget::showMappingPanel(bool show) {
  mappingPanel_->setVisible(show);
  if (!show) return;
  // A dock keeps its height when its widget grows; ask the window for room for the panel
  // (Qt's own API on the dock we are in, when the host docks us in a main window).
  auto* dock = qobject_cast<QDockWidget*>(parentWidget());
  auto* window = dock ? qobject_cast<QMainWindow*>(dock->parentWidget()) : nullptr;
  if (!window || dock->isFloating()) return;
  const Qt::DockWidgetArea area = window->dockWidgetArea(dock);
  const Qt::Orientation along =
      area == Qt::TopDockWidgetArea || area == Qt::BottomDockWidgetArea ? Qt::Vertical
                                                                         : Qt::Horizontal;
  if (along != Qt::Vertical) return;  // beside the viewer it already has the window's height
  const int wanted = sizeHint().height() + (dock->height() - height());
  if (dock->height() < wanted) window->resizeDocks({dock}, {wanted}, Qt::Vertical);
}

void MotionPlayerWidget::showError(QLabel* label, const QString& message) {
  label->setStyleSheet(QLatin1String(kErrorStyle));
  label->setText(message);
  if (label == mappingError_) mappingButton_->setChecked(true);  // where it can be fixed
}

}  // namespace reconsim::motion_player
