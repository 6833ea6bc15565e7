#include "ViewerWidget.h"

#include <QVTKOpenGLNativeWidget.h>
#include <vtkActor.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkHandleWidget.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkPointHandleRepresentation3D.h>
#include <vtkProperty.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include <QCheckBox>
#include <QComboBox>
#include <QFileDialog>
#include <QKeyEvent>
#include <QMenu>
#include <QMouseEvent>
#include <QScrollArea>
#include <QSplitter>
#include <QToolBar>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "CoordinatePanel.h"
#include "reconsim/model/MusclePath.h"
#include "reconsim/model/Units.h"
#include "reconsim/model/WrapPath.h"
#include "reconsim/sdk/ModelSession.h"
#include "reconsim/render/Scene.h"

namespace reconsim::viewer {

namespace {
constexpr int kPickRadius = 6;           // pixels
constexpr int kClickSlop = 3;            // pixels a click may move and stay a click
constexpr double kKeyStepDegrees = 1.0;  // per key timer tick
constexpr double kKeyStepMetres = 0.001;
constexpr int kKeyTickMs = 30;
constexpr double kHandlePixels = 28.0;  // the handle's cursor, across

double distanceToSegment(const QPointF& p, const QPointF& a, const QPointF& b) {
  const QPointF ab = b - a;
  const double len2 = QPointF::dotProduct(ab, ab);
  const double t = len2 > 0 ? std::clamp(QPointF::dotProduct(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  const QPointF d = p - (a + t * ab);
  return std::hypot(d.x(), d.y());
}
}  // namespace

ViewerWidget::ViewerWidget(sdk::ModelSession* session, QWidget* parent)
    : QWidget(parent), session_(session) {
  setObjectName(QStringLiteral("viewer"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(buildToolBar());

  auto* splitter = new QSplitter(Qt::Vertical, this);
  splitter->addWidget(buildView(splitter));
  auto* scroll = new QScrollArea(splitter);
  coordinates_ = new CoordinatePanel(session_, scroll);
  scroll->setWidget(coordinates_);
  scroll->setWidgetResizable(true);
  splitter->addWidget(scroll);
  splitter->setStretchFactor(0, 3);
  splitter->setStretchFactor(1, 1);
  splitter->setSizes({520, 250});  // room for all seven coordinates of the 1990 model
  layout->addWidget(splitter);

  connectControls();
  connectSession();
  rebuildScene();
}

// Camera preset, wireframe, colors, the groups shown, the wraps shown, Screenshot.
QToolBar* ViewerWidget::buildToolBar() {
  auto* bar = new QToolBar(this);
  viewBox_ = new QComboBox(bar);
  viewBox_->setObjectName(QStringLiteral("viewPreset"));
  for (const std::string& v : render::view_names()) viewBox_->addItem(QString::fromStdString(v));
  viewBox_->setToolTip(tr("Camera preset"));
  bar->addWidget(viewBox_);
  wireframeBox_ = new QCheckBox(tr("Wireframe"), bar);
  wireframeBox_->setObjectName(QStringLiteral("wireframe"));
  bar->addWidget(wireframeBox_);
  colorBox_ = new QComboBox(bar);
  colorBox_->setObjectName(QStringLiteral("colorMode"));
  for (const std::string& c : render::color_mode_names())
    colorBox_->addItem(QString::fromStdString(c));
  colorBox_->setToolTip(tr("Muscle colors"));
  bar->addWidget(colorBox_);
  auto* groups = new QToolButton(bar);
  groups->setText(tr("Groups"));
  groups->setToolTip(tr("Show or hide muscle groups"));
  groups->setPopupMode(QToolButton::InstantPopup);
  groupMenu_ = new QMenu(groups);
  groups->setMenu(groupMenu_);
  bar->addWidget(groups);
  wrapButton_ = new QToolButton(bar);
  wrapButton_->setObjectName(QStringLiteral("wraps"));
  wrapButton_->setText(tr("Wraps"));
  wrapButton_->setToolTip(tr("Show or hide the wrap surfaces, all or per segment"));
  wrapButton_->setPopupMode(QToolButton::InstantPopup);
  wrapMenu_ = new QMenu(wrapButton_);
  wrapButton_->setMenu(wrapMenu_);
  bar->addWidget(wrapButton_);
  bar->addAction(tr("Screenshot..."), this, [this] {
    const QString file = QFileDialog::getSaveFileName(
        this, tr("Save screenshot"), QStringLiteral("view.png"), tr("PNG images (*.png)"));
    if (!file.isEmpty() && !saveScreenshot(file)) {
      session_->reportProblem(QStringLiteral("viewer"), tr("could not write %1").arg(file));
    }
  });
  return bar;
}

// The VTK view, with the trackball camera and the path point handle.
QWidget* ViewerWidget::buildView(QWidget* splitter) {
  view_ = new QVTKOpenGLNativeWidget(splitter);
  view_->setObjectName(QStringLiteral("view"));
  window_->SetMultiSamples(0);  // see prepareApplication() in the host
  view_->setRenderWindow(window_);
  view_->setMinimumSize(320, 240);
  view_->setFocusPolicy(Qt::StrongFocus);
  view_->installEventFilter(this);
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  window_->GetInteractor()->SetInteractorStyle(style);
  setUpPointHandle();
  return view_;
}

void ViewerWidget::setUpPointHandle() {
  // The path point handle: a small 3D cursor that moves in the view plane.
  handleRepresentation_->AllOff();
  handleRepresentation_->SetHandleSize(kHandlePixels);
  handleRepresentation_->SetHotSpotSize(1.0);
  handleRepresentation_->GetProperty()->SetColor(1.0, 0.85, 0.1);
  handleRepresentation_->GetProperty()->SetLineWidth(2.0);
  handleRepresentation_->GetSelectedProperty()->SetColor(1.0, 0.4, 0.1);
  handleRepresentation_->GetSelectedProperty()->SetLineWidth(3.0);
  handle_->SetInteractor(window_->GetInteractor());
  handle_->SetRepresentation(handleRepresentation_);
  handle_->AddObserver(vtkCommand::StartInteractionEvent, this, &ViewerWidget::onHandleStart);
  handle_->AddObserver(vtkCommand::InteractionEvent, this, &ViewerWidget::onHandleMoved);
  handle_->AddObserver(vtkCommand::EndInteractionEvent, this, &ViewerWidget::onHandleReleased);
}

void ViewerWidget::connectControls() {
  connect(view_, &QOpenGLWidget::frameSwapped, this, [this] {
    if (!viewFitted_ && scene_) {
      // The first frame gives the widget its real size: fit the camera to it.
      viewFitted_ = true;
      scene_->set_view(render::parse_view(viewBox_->currentText().toStdString()));
      render();
    }
    emit frameRendered();
  });
  connect(viewBox_, &QComboBox::currentTextChanged, this, [this](const QString& v) {
    if (!scene_) return;
    scene_->set_view(render::parse_view(v.toStdString()));
    render();
  });
  connect(wireframeBox_, &QCheckBox::toggled, this, [this](bool on) {
    options_.wireframe = on;
    if (scene_) scene_->set_options(options_);
    refresh();
  });
  connect(colorBox_, &QComboBox::currentTextChanged, this, [this](const QString& c) {
    options_.color_by = c.toStdString();
    if (scene_) scene_->set_options(options_);
    refresh();
  });
  keyTimer_.setInterval(kKeyTickMs);
  connect(&keyTimer_, &QTimer::timeout, this, &ViewerWidget::stepHeldKeys);
}

void ViewerWidget::connectSession() {
  connect(session_, &sdk::ModelSession::modelChanged, this, &ViewerWidget::onModelChanged);
  connect(session_, &sdk::ModelSession::poseChanged, this, [this] {
    coordinates_->showPose();
    refresh();
  });
  connect(session_, &sdk::ModelSession::selectionChanged, this, &ViewerWidget::applySelection);
  connect(session_, &sdk::ModelSession::modelClosed, this, [this] {
    if (!session_->hasModel()) rebuildScene();
  });
}

ViewerWidget::~ViewerWidget() {
  handle_->RemoveAllObservers();
  handle_->SetEnabled(0);
  if (scene_) window_->RemoveRenderer(scene_->renderer());
  showEmpty(false);
}

void ViewerWidget::onModelChanged(const sdk::ModelChange& change) {
  using Kind = sdk::ModelChange::Kind;
  if (change.kind == Kind::Everything || change.kind == Kind::MuscleList) {
    rebuildScene();
    return;
  }
  // An edit may add or move wrap objects: the segments listed follow.
  rebuildWrapMenu();
  applyWrapOptions();
  if (scene_) scene_->set_options(options_);
  // A coordinate change (SetCoordinate) moves only its value: the sliders stay
  // (one of them may be the sender, in the middle of its release).
  coordinates_->showPose();
  refresh();
}

void ViewerWidget::rebuildScene() {
  // The handle lives in the scene's renderer: off before that goes.
  handleMuscle_ = handlePoint_ = -1;
  handleDragging_ = false;
  handle_->SetEnabled(0);
  handle_->SetCurrentRenderer(nullptr);
  if (scene_) window_->RemoveRenderer(scene_->renderer());
  scene_.reset();
  coordinates_->rebuild();
  rebuildGroupMenu();
  rebuildWrapMenu();
  if (!session_->hasModel()) {
    showEmpty(true);
    render();
    return;
  }
  showEmpty(false);
  options_.highlight.clear();
  applyWrapOptions();
  try {
    scene_ = std::make_unique<render::ModelScene>(session_->model(),
                                                  session_->modelFolder().toStdString(), options_);
  } catch (const std::exception& error) {
    session_->reportProblem(QStringLiteral("viewer"), QString::fromUtf8(error.what()));
    return;
  }
  for (const std::string& w : scene_->warnings()) {
    session_->reportProblem(QStringLiteral("viewer"), QString::fromStdString(w));
  }
  window_->AddRenderer(scene_->renderer());
  scene_->update(session_->model(), session_->state());
  applyVisibility();
  scene_->set_view(render::parse_view(viewBox_->currentText().toStdString()));
  applySelection();
}

void ViewerWidget::showEmpty(bool empty) {
  // A render window without a renderer does not clear: it would keep showing the
  // last frame, i.e. the model just closed. The empty renderer paints it over.
  if (empty && !window_->HasRenderer(empty_)) {
    empty_->SetBackground(0.13, 0.15, 0.19);  // the scenes' lower background colour
    window_->AddRenderer(empty_);
  } else if (!empty && window_->HasRenderer(empty_)) {
    window_->RemoveRenderer(empty_);
  }
}

bool ViewerWidget::showsModel() const {
  return scene_ != nullptr;
}

void ViewerWidget::refresh() {
  if (!scene_ || !session_->hasModel()) return;
  scene_->update(session_->model(), session_->state());
  applyVisibility();
  placeHandle();
  render();
}

void ViewerWidget::placeHandle() {
  if (handleDragging_) return;  // the user holds it
  int m = -1, k = -1;
  if (scene_ && session_->hasModel()) {
    m = session_->selectedMuscle();
    k = session_->selectedPathPoint();
    const Model& model = session_->model();
    if (m < 0 || m >= static_cast<int>(model.muscles.size()) || k < 0 ||
        k >= static_cast<int>(model.muscles[m].points.size())) {
      m = k = -1;
    }
  }
  handleMuscle_ = m;
  handlePoint_ = k;
  if (m < 0) {
    handle_->SetEnabled(0);
    return;
  }
  const Eigen::Vector3d x =
      point_in_root(session_->model(), session_->model().muscles[m].points[k], session_->state());
  double position[3] = {x.x(), x.y(), x.z()};
  if (handle_->GetCurrentRenderer() != scene_->renderer()) {
    handle_->SetEnabled(0);
    handle_->SetCurrentRenderer(scene_->renderer());
    handleRepresentation_->SetRenderer(scene_->renderer());
  }
  handleRepresentation_->SetWorldPosition(position);
  if (!handle_->GetEnabled()) handle_->SetEnabled(1);
}

Eigen::Vector3d ViewerWidget::handleInSegment() const {
  double position[3];
  handleRepresentation_->GetWorldPosition(position);
  const PathPoint& p = session_->model().muscles[handleMuscle_].points[handlePoint_];
  return session_->state().segment_to_root[p.segment].inverse().apply(
      Eigen::Vector3d(position[0], position[1], position[2]));
}

bool ViewerWidget::handleOnExistingPoint() const {
  // An undo may have taken the point away while the handle was held.
  if (!session_->hasModel() || handleMuscle_ < 0) return false;
  const Model& model = session_->model();
  return handleMuscle_ < static_cast<int>(model.muscles.size()) && handlePoint_ >= 0 &&
         handlePoint_ < static_cast<int>(model.muscles[handleMuscle_].points.size());
}

void ViewerWidget::onHandleStart(vtkObject*, unsigned long, void*) {
  handleDragging_ = handleOnExistingPoint();
}

void ViewerWidget::onHandleMoved(vtkObject*, unsigned long, void*) {
  if (!handleDragging_ || !scene_ || !handleOnExistingPoint()) return;
  // The preview: the scene of a copy of the model with the point where the handle is.
  Model preview = session_->model();
  preview.muscles[handleMuscle_].points[handlePoint_].position = handleInSegment();
  try {
    const State state = render::evaluated_state(preview, session_->state());
    scene_->update(preview, state);
    applyVisibility();
  } catch (const std::exception& error) {
    session_->reportProblem(QStringLiteral("viewer"), QString::fromUtf8(error.what()));
  }
}

void ViewerWidget::onHandleReleased(vtkObject*, unsigned long, void*) {
  if (!handleDragging_) return;
  handleDragging_ = false;
  if (!handleOnExistingPoint()) return refresh();
  const Muscle& muscle = session_->model().muscles[handleMuscle_];
  const Eigen::Vector3d position = handleInSegment();
  if (position == muscle.points[handlePoint_].position) return refresh();
  QString error;
  // The edit's modelChanged refreshes the scene (and puts the handle on the point).
  if (!session_->apply(MovePathPoint{muscle.name, handlePoint_, position}, &error)) {
    session_->reportProblem(QStringLiteral("viewer"), error);
    refresh();
  }
}

bool ViewerWidget::handleShown() const {
  return handleMuscle_ >= 0 && handle_->GetEnabled();
}

QPointF ViewerWidget::handleScreenPosition() const {
  if (!handleShown()) return {-1, -1};
  double position[3];
  handleRepresentation_->GetWorldPosition(position);
  vtkRenderer* renderer = scene_->renderer();
  renderer->SetWorldPoint(position[0], position[1], position[2], 1.0);
  renderer->WorldToDisplay();
  double d[3];
  renderer->GetDisplayPoint(d);
  const double ratio = view_->devicePixelRatioF();
  const int* size = window_->GetSize();
  return {d[0] / ratio, (size[1] - d[1]) / ratio};
}

void ViewerWidget::render() {
  window_->Render();
  view_->update();
}

void ViewerWidget::applySelection() {
  if (!scene_ || !session_->hasModel()) return;
  options_.highlight.clear();
  const int m = session_->selectedMuscle();
  if (m >= 0 && m < static_cast<int>(session_->model().muscles.size())) {
    std::string name = session_->model().muscles[m].name;
    const int k = session_->selectedPathPoint();
    if (k >= 0) name += ":" + std::to_string(k + 1);
    options_.highlight.push_back(name);
  }
  scene_->set_options(options_);
  refresh();
}

void ViewerWidget::rebuildGroupMenu() {
  groupMenu_->clear();
  if (!session_->hasModel()) return;
  for (const MuscleGroup& g : session_->model().groups) {
    const QString name = QString::fromStdString(g.name);
    QAction* a = groupMenu_->addAction(name);
    a->setCheckable(true);
    a->setChecked(!hiddenGroups_.contains(name));
    connect(a, &QAction::toggled, this, [this, name](bool on) { setGroupVisible(name, on); });
  }
}

void ViewerWidget::setGroupVisible(const QString& group, bool visible) {
  if (visible) {
    hiddenGroups_.remove(group);
  } else {
    hiddenGroups_.insert(group);
  }
  refresh();
}

void ViewerWidget::rebuildWrapMenu() {
  wrapMenu_->clear();
  // The segments that hold wraps, in model order, with how many.
  std::vector<std::pair<QString, int>> segments;
  if (session_->hasModel()) {
    const Model& model = session_->model();
    std::vector<int> count(model.segments.size(), 0);
    for (const WrapObject& w : model.wrap_objects) {
      if (w.segment >= 0 && w.segment < static_cast<int>(count.size())) ++count[w.segment];
    }
    for (std::size_t s = 0; s < count.size(); ++s) {
      if (count[s] > 0) segments.emplace_back(QString::fromStdString(model.segments[s].name), count[s]);
    }
  }
  wrapButton_->setEnabled(!segments.empty());
  if (segments.empty()) return;
  QAction* all = wrapMenu_->addAction(tr("Show wraps"));
  all->setObjectName(QStringLiteral("showWraps"));
  all->setCheckable(true);
  all->setChecked(wrapsShown_);
  connect(all, &QAction::toggled, this, [this](bool on) { setWrapsVisible(on); });
  wrapMenu_->addSeparator();
  for (const auto& [name, n] : segments) {
    QAction* a = wrapMenu_->addAction(tr("%1 (%2)").arg(name).arg(n));
    a->setCheckable(true);
    a->setChecked(!hiddenWrapSegments_.contains(name));
    a->setEnabled(wrapsShown_);
    const QString segment = name;
    connect(a, &QAction::toggled, this,
            [this, segment](bool on) { setSegmentWrapsVisible(segment, on); });
  }
}

void ViewerWidget::applyWrapOptions() {
  // Only segments the model has: a name kept from another model would be refused.
  options_.show_wraps = wrapsShown_;
  options_.hide_wraps.clear();
  if (!session_->hasModel()) return;
  for (const Segment& segment : session_->model().segments) {
    if (hiddenWrapSegments_.contains(QString::fromStdString(segment.name))) {
      options_.hide_wraps.push_back(segment.name);
    }
  }
}

void ViewerWidget::setWrapsVisible(bool visible) {
  wrapsShown_ = visible;
  rebuildWrapMenu();
  applyWrapOptions();
  if (scene_) scene_->set_options(options_);
  refresh();
}

void ViewerWidget::setSegmentWrapsVisible(const QString& segment, bool visible) {
  if (visible) {
    hiddenWrapSegments_.remove(segment);
  } else {
    hiddenWrapSegments_.insert(segment);
  }
  applyWrapOptions();
  if (scene_) scene_->set_options(options_);
  refresh();
}

int ViewerWidget::shownWrapCount() const {
  if (!scene_ || !session_->hasModel()) return 0;
  int shown = 0;
  for (int k = 0; k < static_cast<int>(session_->model().wrap_objects.size()); ++k) {
    if (vtkActor* actor = scene_->wrap_actor(k)) shown += actor->GetVisibility() ? 1 : 0;
  }
  return shown;
}

void ViewerWidget::applyVisibility() {
  // ModelScene draws every muscle; a muscle is hidden when all its groups are
  // (a muscle of two groups stays while one of them is shown).
  if (!scene_) return;
  const Model& model = session_->model();
  for (int m = 0; m < static_cast<int>(model.muscles.size()); ++m) {
    bool visible = model.muscles[m].groups.empty();
    for (const std::string& g : model.muscles[m].groups) {
      visible |= !hiddenGroups_.contains(QString::fromStdString(g));
    }
    if (vtkActor* actor = scene_->muscle_actor(m)) actor->SetVisibility(visible);
  }
}

QImage ViewerWidget::grabFrame() {
  render();
  return view_->grabFramebuffer();
}

bool ViewerWidget::saveScreenshot(const QString& png) {
  return grabFrame().save(png, "PNG");
}

bool ViewerWidget::pointOnScreen(int muscle, int point, QPointF* where) const {
  if (!scene_ || !session_->hasModel()) return false;
  const Model& model = session_->model();
  if (muscle < 0 || muscle >= static_cast<int>(model.muscles.size())) return false;
  const Muscle& mu = model.muscles[muscle];
  if (point < 0 || point >= static_cast<int>(mu.points.size())) return false;
  return worldOnScreen(point_in_root(model, mu.points[point], session_->state()), where);
}

bool ViewerWidget::worldOnScreen(const Eigen::Vector3d& x, QPointF* where) const {
  if (!scene_) return false;
  vtkRenderer* renderer = scene_->renderer();
  renderer->SetWorldPoint(x.x(), x.y(), x.z(), 1.0);
  renderer->WorldToDisplay();
  double d[3];
  renderer->GetDisplayPoint(d);
  // Display coordinates are device pixels from the bottom left.
  const double ratio = view_->devicePixelRatioF();
  const int* size = window_->GetSize();
  *where = QPointF(d[0] / ratio, (size[1] - d[1]) / ratio);
  return d[2] >= 0.0 && d[2] <= 1.0;
}

QPointF ViewerWidget::screenPosition(int muscle, int point) const {
  QPointF p;
  return pointOnScreen(muscle, point, &p) ? p : QPointF(-1, -1);
}

bool ViewerWidget::pickAt(const QPoint& position) {
  if (!scene_ || !session_->hasModel()) return false;
  const Model& model = session_->model();
  const State& state = session_->state();
  int bestMuscle = -1, bestPoint = -1;
  double best = kPickRadius, bestPointDistance = kPickRadius;
  std::vector<Eigen::Vector3d> drawn;
  for (int m = 0; m < static_cast<int>(model.muscles.size()); ++m) {
    vtkActor* actor = scene_->muscle_actor(m);
    if (actor && !actor->GetVisibility()) continue;
    const Muscle& mu = model.muscles[m];
    for (int k = 0; k < static_cast<int>(mu.points.size()); ++k) {
      if (!is_point_active(mu.points[k], state)) continue;
      QPointF p;
      if (!pointOnScreen(m, k, &p)) continue;
      const double toPoint = std::hypot(p.x() - position.x(), p.y() - position.y());
      if (toPoint < bestPointDistance) {
        bestPointDistance = toPoint;
        bestMuscle = m;
        bestPoint = k;
        best = -1;  // a path point wins over any line
      }
    }
    if (best < 0) continue;
    // The line as drawn: along the arcs of the wraps it touches.
    muscle_path_polyline(model, m, state, drawn);
    QPointF previous;
    bool havePrevious = false;
    for (const Eigen::Vector3d& x : drawn) {
      QPointF p;
      if (!worldOnScreen(x, &p)) {
        havePrevious = false;
        continue;
      }
      if (havePrevious) {
        const double toLine = distanceToSegment(position, previous, p);
        if (toLine < best) {
          best = toLine;
          bestMuscle = m;
          bestPoint = -1;
        }
      }
      previous = p;
      havePrevious = true;
    }
  }
  session_->setSelection(bestMuscle, bestPoint);
  return bestMuscle >= 0;
}

bool ViewerWidget::eventFilter(QObject* watched, QEvent* event) {
  if (watched == view_) {
    switch (event->type()) {
      case QEvent::MouseButtonPress: {
        auto* e = static_cast<QMouseEvent*>(event);
        if (e->button() == Qt::LeftButton) pressPosition_ = e->pos();
        break;
      }
      case QEvent::MouseButtonRelease: {
        auto* e = static_cast<QMouseEvent*>(event);
        if (e->button() == Qt::LeftButton &&
            (e->pos() - pressPosition_).manhattanLength() <= kClickSlop) {
          pickAt(e->pos());
        }
        break;
      }
      case QEvent::KeyPress:
        // Every key stops here: VTK's own keys (w, s, e, q, ...) would change all
        // actors or try to end the program.
        handleKey(static_cast<QKeyEvent*>(event), true);
        return true;
      case QEvent::KeyRelease:
        handleKey(static_cast<QKeyEvent*>(event), false);
        return true;
      default:
        break;
    }
  }
  return QWidget::eventFilter(watched, event);
}

bool ViewerWidget::handleKey(QKeyEvent* event, bool pressed) {
  if (!session_->hasModel() || event->text().isEmpty()) return false;
  const std::string text = event->text().toStdString();
  const Model& model = session_->model();
  // The joint file's keys: the first key of a coordinate moves it up, the second
  // down (a single key moves it down with Shift, whose text is then upper case).
  for (int c = 0; c < static_cast<int>(model.coordinates.size()); ++c) {
    const std::vector<std::string>& keys = model.coordinates[c].keys;
    int direction = 0;
    for (std::size_t i = 0; i < keys.size() && !direction; ++i) {
      if (keys[i] == text) {
        direction = i == 0 ? 1 : -1;
      } else if (keys.size() == 1 &&
                 QString::fromStdString(keys[0]).toUpper().toStdString() == text) {
        direction = -1;
      }
    }
    if (!direction) continue;
    if (event->isAutoRepeat()) return true;
    if (pressed) {
      held_[c] = direction;
      stepHeldKeys();
      keyTimer_.start();
    } else {
      held_.erase(c);
      if (held_.empty()) keyTimer_.stop();
      coordinates_->commit(c);
    }
    return true;
  }
  return false;
}

void ViewerWidget::stepHeldKeys() {
  if (!session_->hasModel()) return;
  for (const auto& [c, direction] : held_) {
    const Coordinate& coordinate = session_->model().coordinates[c];
    const double step = coordinate.kind == CoordinateKind::Rotational
                            ? degrees_to_radians(kKeyStepDegrees)
                            : kKeyStepMetres;
    session_->setCoordinate(c, session_->state().q[c] + direction * step);
  }
}

}  // namespace reconsim::viewer
