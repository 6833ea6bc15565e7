#include "OsteotomyView3D.h"

#include <QVTKOpenGLNativeWidget.h>
#include <vtkActor.h>
#include <vtkBoxRepresentation.h>
#include <vtkBoxWidget2.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImplicitPlaneRepresentation.h>
#include <vtkImplicitPlaneWidget2.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkTransform.h>

#include <Eigen/Geometry>
#include <QButtonGroup>
#include <QHBoxLayout>
#include <QLabel>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "reconsim/render/BoneCut.h"
#include "reconsim/render/BoneGeometry.h"
#include "reconsim/render/CameraPresets.h"
#include "reconsim/render/ColorModes.h"
#include "reconsim/sdk/ToolWidgets.h"

namespace reconsim::osteotomy {

namespace {
constexpr double kPlanePlaceFactor = 1.15;  // the plane's outline a little larger than the bones
constexpr double kBoxPlaceFactor = 1.05;    // the box clear of the fragment (and its cap)
constexpr double kMovedColor[3] = {0.93, 0.55, 0.20};  // the 2D preview's orange
constexpr double kPlaneColor[3] = {0.35, 0.65, 0.95};
constexpr double kEmptyHalfSize = 0.05;  // m: the box shown when there are no bones

// The meshes as one (indices offset), for one actor per fragment.
BoneMesh merged(const std::vector<BoneMesh>& meshes) {
  BoneMesh all;
  for (const BoneMesh& mesh : meshes) {
    const int offset = static_cast<int>(all.vertices.size());
    all.vertices.insert(all.vertices.end(), mesh.vertices.begin(), mesh.vertices.end());
    for (const std::vector<int>& polygon : mesh.polygons) {
      std::vector<int> shifted = polygon;
      for (int& index : shifted) index += offset;
      all.polygons.push_back(std::move(shifted));
    }
  }
  return all;  // no normals: to_poly_data computes them (and keeps the cap's crease sharp)
}

int polygonCount(const std::vector<BoneMesh>& meshes) {
  int count = 0;
  for (const BoneMesh& mesh : meshes) count += static_cast<int>(mesh.polygons.size());
  return count;
}

void showMesh(vtkActor* actor, const BoneMesh& mesh) {
  auto* mapper = vtkPolyDataMapper::SafeDownCast(actor->GetMapper());
  if (mesh.polygons.empty()) {
    actor->SetVisibility(0);
    return;
  }
  mapper->SetInputData(render::to_poly_data(mesh));
  actor->SetVisibility(1);
}

vtkSmartPointer<vtkMatrix4x4> toVtk(const Eigen::Isometry3d& t) {
  auto matrix = vtkSmartPointer<vtkMatrix4x4>::New();
  const Eigen::Matrix4d m = t.matrix();
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) matrix->SetElement(r, c, m(r, c));
  }
  return matrix;
}

QVariantList rowByRow(vtkMatrix4x4* matrix) {
  QVariantList numbers;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) numbers << matrix->GetElement(r, c);
  }
  return numbers;
}

bool toVector(const QVariantList& list, Eigen::Vector3d* v) {
  if (list.size() != 3) return false;
  for (int k = 0; k < 3; ++k) (*v)[k] = list[k].toDouble();
  return v->allFinite();
}

void bonePropertyLook(vtkProperty* p, const double color[3]) {
  p->SetColor(color[0], color[1], color[2]);
  p->SetSpecular(0.15);
  p->SetSpecularPower(20);
  p->SetDiffuse(0.85);
  p->SetAmbient(0.12);
}
}  // namespace

OsteotomyView3D::OsteotomyView3D(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("osteotomyView3D"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addLayout(buildDragModeBar());
  layout->addWidget(buildView(), 1);
  addBoneActors();
  setUpPlaneWidget();
  setUpBoxWidget();
  status_ = new QLabel(this);
  status_->setObjectName(QStringLiteral("view3dStatus"));
  status_->setWordWrap(true);
  layout->addWidget(status_);
  note_ = sdk::newErrorLabel(QStringLiteral("view3dNote"), this);
  note_->hide();
  layout->addWidget(note_);

  connect(planeButton_, &QToolButton::toggled, this, [this](bool on) {
    if (on) setDragMode(DragMode::Plane);
  });
  connect(fragmentButton_, &QToolButton::toggled, this, [this](bool on) {
    if (on) setDragMode(DragMode::Fragment);
  });
  connect(view_, &QOpenGLWidget::frameSwapped, this, [this] {
    if (!cameraFitted_ && !bones_.empty()) {
      // The first frame gives the widget its real size: fit the camera to it.
      cameraFitted_ = true;
      fitCamera();
      render();
    }
  });
  clear();
}

// Which of the two widgets a drag moves: the plane or the fragment.
QLayout* OsteotomyView3D::buildDragModeBar() {
  auto* bar = new QHBoxLayout;
  bar->addWidget(new QLabel(tr("Drag"), this));
  planeButton_ = new QToolButton(this);
  planeButton_->setObjectName(QStringLiteral("dragPlane"));
  planeButton_->setText(tr("Plane"));
  planeButton_->setToolTip(
      tr("Drag the cutting plane: push it along its normal, turn the arrow, move the sphere"));
  fragmentButton_ = new QToolButton(this);
  fragmentButton_->setObjectName(QStringLiteral("dragFragment"));
  fragmentButton_->setText(tr("Fragment"));
  fragmentButton_->setToolTip(
      tr("Drag the moving fragment's box: the centre (or the middle button) moves it, a face "
         "turns it, about the typed pivot"));
  auto* buttons = new QButtonGroup(this);
  for (QToolButton* b : {planeButton_, fragmentButton_}) {
    b->setCheckable(true);
    buttons->addButton(b);
    bar->addWidget(b);
  }
  planeButton_->setChecked(true);
  bar->addStretch(1);
  return bar;
}

QWidget* OsteotomyView3D::buildView() {
  view_ = new QVTKOpenGLNativeWidget(this);
  view_->setObjectName(QStringLiteral("osteotomyVtk"));
  window_->SetMultiSamples(0);  // as the viewer: see prepareApplication() in the host
  view_->setRenderWindow(window_);
  view_->setMinimumSize(200, 240);
  view_->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  window_->GetInteractor()->SetInteractorStyle(style);
  renderer_->SetBackground(0.13, 0.15, 0.19);
  renderer_->SetBackground2(0.36, 0.40, 0.47);
  renderer_->GradientBackgroundOn();
  window_->AddRenderer(renderer_);
  return view_;
}

// The fixed and the moving fragment, hidden until there are bones.
void OsteotomyView3D::addBoneActors() {
  const double bone[3] = {render::kBoneColor.r, render::kBoneColor.g, render::kBoneColor.b};
  for (vtkActor* actor : {fixedActor_.Get(), movingActor_.Get()}) {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->ScalarVisibilityOff();
    actor->SetMapper(mapper);
    actor->SetVisibility(0);
    renderer_->AddActor(actor);
  }
  bonePropertyLook(fixedActor_->GetProperty(), bone);
  bonePropertyLook(movingActor_->GetProperty(), kMovedColor);
}

void OsteotomyView3D::setUpPlaneWidget() {
  // The plane: its outline stays put around the bones, the plane may leave it (a typed
  // point outside the bones is kept as typed), and it does not scale.
  planeRepresentation_->SetPlaceFactor(kPlanePlaceFactor);
  planeRepresentation_->OutlineTranslationOff();
  planeRepresentation_->ScaleEnabledOff();
  planeRepresentation_->OutsideBoundsOn();
  planeRepresentation_->ConstrainToWidgetBoundsOff();
  planeRepresentation_->GetPlaneProperty()->SetColor(kPlaneColor[0], kPlaneColor[1],
                                                     kPlaneColor[2]);
  planeRepresentation_->GetPlaneProperty()->SetOpacity(0.3);
  planeRepresentation_->GetSelectedPlaneProperty()->SetOpacity(0.45);
  planeWidget_->SetInteractor(window_->GetInteractor());
  planeWidget_->SetRepresentation(planeRepresentation_);
  planeWidget_->SetCurrentRenderer(renderer_);
  planeRepresentation_->SetRenderer(renderer_);
  planeWidget_->AddObserver(vtkCommand::StartInteractionEvent, this,
                            &OsteotomyView3D::onPlaneStart);
  planeWidget_->AddObserver(vtkCommand::InteractionEvent, this,
                            &OsteotomyView3D::onPlaneInteraction);
  planeWidget_->AddObserver(vtkCommand::EndInteractionEvent, this, &OsteotomyView3D::onPlaneEnd);
}

void OsteotomyView3D::setUpBoxWidget() {
  // The fragment's box: a rigid motion only.
  boxRepresentation_->SetPlaceFactor(kBoxPlaceFactor);
  boxRepresentation_->GetOutlineProperty()->SetColor(kMovedColor[0], kMovedColor[1],
                                                     kMovedColor[2]);
  boxWidget_->SetInteractor(window_->GetInteractor());
  boxWidget_->SetRepresentation(boxRepresentation_);
  boxWidget_->SetCurrentRenderer(renderer_);
  boxRepresentation_->SetRenderer(renderer_);
  boxWidget_->ScalingEnabledOff();
  boxWidget_->MoveFacesEnabledOff();
  boxWidget_->TranslationEnabledOn();
  boxWidget_->RotationEnabledOn();
  boxWidget_->AddObserver(vtkCommand::StartInteractionEvent, this, &OsteotomyView3D::onBoxStart);
  boxWidget_->AddObserver(vtkCommand::InteractionEvent, this, &OsteotomyView3D::onBoxInteraction);
  boxWidget_->AddObserver(vtkCommand::EndInteractionEvent, this, &OsteotomyView3D::onBoxEnd);
}

OsteotomyView3D::~OsteotomyView3D() {
  planeWidget_->RemoveAllObservers();
  boxWidget_->RemoveAllObservers();
  planeWidget_->SetEnabled(0);
  boxWidget_->SetEnabled(0);
}

void OsteotomyView3D::setBones(std::vector<BoneMesh> bones) {
  if (bones == bones_ && (!bones_.empty() || bounds_[1] > bounds_[0])) return;
  bones_ = std::move(bones);
  cutValid_ = false;
  showingCut_ = false;
  boxPlaced_ = false;
  Eigen::Vector3d min = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d max = -min;
  for (const BoneMesh& mesh : bones_) {
    for (const Eigen::Vector3d& v : mesh.vertices) {
      min = min.cwiseMin(v);
      max = max.cwiseMax(v);
    }
  }
  if (!(min.array() <= max.array()).all()) {  // no vertex: a box about the origin
    min = Eigen::Vector3d::Constant(-kEmptyHalfSize);
    max = -min;
  }
  for (int k = 0; k < 3; ++k) {
    bounds_[2 * k] = min[k];
    bounds_[2 * k + 1] = max[k];
  }
  planeRepresentation_->PlaceWidget(bounds_);
  if (havePlane_) {
    planeRepresentation_->SetOrigin(point_.data());
    planeRepresentation_->SetNormal(normal_.data());
  }
  cameraFitted_ = isVisible();
  fitCamera();
}

void OsteotomyView3D::setPlane(const Eigen::Vector3d& point, const Eigen::Vector3d& normal) {
  havePlane_ = point.allFinite() && normal.allFinite() && normal.norm() > 0.0;
  if (!havePlane_) {
    updateWidgets();
    return;
  }
  point_ = point;
  normal_ = normal.normalized();
  if (!draggingPlane_) {
    planeRepresentation_->SetOrigin(point_.data());
    planeRepresentation_->SetNormal(normal_.data());
  }
  updateWidgets();
}

void OsteotomyView3D::recut() {
  if (cutValid_ && cutPoint_ == point_ && cutNormal_ == normal_) return;
  cutValid_ = false;
  const render::SegmentFragments cut = render::cut_bones(bones_, point_, normal_);  // may throw
  below_ = cut.below;
  above_ = cut.above;
  belowPolygons_ = polygonCount(below_);
  abovePolygons_ = polygonCount(above_);
  cutPoint_ = point_;
  cutNormal_ = normal_;
  cutValid_ = true;
  showingCut_ = false;  // the actors hold the old cut
}

void OsteotomyView3D::showCut(bool movingAbove, const Eigen::Isometry3d& moved) {
  if (bones_.empty() || !havePlane_) {
    showUncut(bones_.empty() ? tr("The bone has no surface to cut") : QString());
    return;
  }
  try {
    recut();
  } catch (const std::exception& error) {
    showUncut(tr("The bones cannot be cut there: %1").arg(QString::fromUtf8(error.what())));
    return;
  }
  if (!showingCut_ || movingAbove != movingAbove_) {
    showMesh(fixedActor_, merged(movingAbove ? below_ : above_));
    showMesh(movingActor_, merged(movingAbove ? above_ : below_));
    boxPlaced_ = false;  // around the new moving fragment
  }
  showingCut_ = true;
  movingAbove_ = movingAbove;
  moved_ = moved;
  movingActor_->SetUserMatrix(toVtk(moved));
  if (!draggingBox_) placeBox();
  status_->setText(tr("Gray stays, orange moves (drawn where it goes)"));
  updateWidgets();
  render();
}

void OsteotomyView3D::showUncut(const QString& why) {
  showingCut_ = false;
  boxPlaced_ = false;
  if (bones_.empty()) {
    fixedActor_->SetVisibility(0);
  } else {
    showMesh(fixedActor_, merged(bones_));
  }
  movingActor_->SetVisibility(0);
  status_->setText(why);
  updateWidgets();
  render();
}

void OsteotomyView3D::setNote(const QString& note) {
  note_->setText(note);
  note_->setVisible(!note.isEmpty());
}

void OsteotomyView3D::clear() {
  setBones({});
  havePlane_ = false;
  showUncut(QString());
}

void OsteotomyView3D::setDragMode(DragMode mode) {
  mode_ = mode;
  (mode == DragMode::Plane ? planeButton_ : fragmentButton_)->setChecked(true);
  updateWidgets();
  render();
}

void OsteotomyView3D::placeBox() {
  double bounds[6];
  vtkPolyData* fragment = vtkPolyData::SafeDownCast(movingActor_->GetMapper()->GetInput());
  if (!fragment || fragment->GetNumberOfPoints() == 0) {
    boxPlaced_ = false;
    return;
  }
  fragment->GetBounds(bounds);
  boxRepresentation_->PlaceWidget(bounds);
  vtkNew<vtkPolyData> box;
  boxRepresentation_->GetPolyData(box);
  for (int i = 0; i < 8; ++i) {
    double p[3];
    box->GetPoints()->GetPoint(i, p);
    placedCorners_[i] = Eigen::Vector3d(p[0], p[1], p[2]);
  }
  vtkNew<vtkTransform> transform;
  transform->SetMatrix(toVtk(moved_));
  boxRepresentation_->SetTransform(transform);
  boxPlaced_ = true;
}

Eigen::Isometry3d OsteotomyView3D::boxTransform() const {
  // The rigid motion taking the placed corners to the box's corners now (the box does
  // not scale; a least-squares fit also absorbs the rounding of its points).
  vtkNew<vtkPolyData> box;
  boxRepresentation_->GetPolyData(box);
  Eigen::Matrix<double, 3, 8> from, to;
  for (int i = 0; i < 8; ++i) {
    double p[3];
    box->GetPoints()->GetPoint(i, p);
    from.col(i) = placedCorners_[i];
    to.col(i) = Eigen::Vector3d(p[0], p[1], p[2]);
  }
  Eigen::Isometry3d t;
  t.matrix() = Eigen::umeyama(from, to, false);
  return t;
}

void OsteotomyView3D::updateWidgets() {
  const bool plane = mode_ == DragMode::Plane && havePlane_ && !bones_.empty();
  const bool box = mode_ == DragMode::Fragment && showingCut_ && boxPlaced_;
  if (planeWidget_->GetEnabled() != plane) planeWidget_->SetEnabled(plane);
  if (boxWidget_->GetEnabled() != box) boxWidget_->SetEnabled(box);
}

void OsteotomyView3D::fitCamera() {
  render::apply_view(renderer_, render::View::Fitted, bounds_);
}

void OsteotomyView3D::render() {
  window_->Render();
  view_->update();
}

void OsteotomyView3D::onPlaneStart(vtkObject*, unsigned long, void*) {
  draggingPlane_ = true;
}

void OsteotomyView3D::onPlaneInteraction(vtkObject*, unsigned long, void*) {
  double origin[3], normal[3];
  planeRepresentation_->GetOrigin(origin);
  planeRepresentation_->GetNormal(normal);
  const Eigen::Vector3d point(origin[0], origin[1], origin[2]);
  const Eigen::Vector3d unit(normal[0], normal[1], normal[2]);
  if (!point.allFinite() || !unit.allFinite() || !(unit.norm() > 0.0)) return;
  emit planeDragged(point, unit);
}

void OsteotomyView3D::onPlaneEnd(vtkObject*, unsigned long, void*) {
  draggingPlane_ = false;
}

void OsteotomyView3D::onBoxStart(vtkObject*, unsigned long, void*) {
  draggingBox_ = boxPlaced_;
}

void OsteotomyView3D::onBoxInteraction(vtkObject*, unsigned long, void*) {
  if (!draggingBox_) return;
  const Eigen::Isometry3d moved = boxTransform();
  if (!moved.matrix().allFinite()) return;
  // Drawn at once, so that the fragment follows the hand even before the tool answers.
  movingActor_->SetUserMatrix(toVtk(moved));
  emit fragmentDragged(moved);
}

void OsteotomyView3D::onBoxEnd(vtkObject*, unsigned long, void*) {
  if (!draggingBox_) return;
  draggingBox_ = false;
  // The box where the typed values (the tool's answer to the drag) put the fragment.
  if (showingCut_) placeBox();
  render();
}

QVariantList OsteotomyView3D::movingMatrix() const {
  if (!showingCut_ || !movingActor_->GetVisibility()) return {};
  return rowByRow(movingActor_->GetUserMatrix());
}

int OsteotomyView3D::fragmentPolygons(bool moving) const {
  if (!showingCut_) return 0;
  return moving == movingAbove_ ? abovePolygons_ : belowPolygons_;
}

QVariantList OsteotomyView3D::widgetPlane() const {
  double origin[3], normal[3];
  planeRepresentation_->GetOrigin(origin);
  planeRepresentation_->GetNormal(normal);
  return {origin[0], origin[1], origin[2], normal[0], normal[1], normal[2]};
}

QVariantList OsteotomyView3D::widgetTransform() const {
  if (!boxPlaced_) return {};
  return rowByRow(toVtk(boxTransform()));
}

bool OsteotomyView3D::dragPlane(const QVariantList& origin, const QVariantList& normal) {
  Eigen::Vector3d o, n;
  if (!planeWidget_->GetEnabled() || !toVector(origin, &o) || !toVector(normal, &n)) return false;
  planeWidget_->InvokeEvent(vtkCommand::StartInteractionEvent, nullptr);
  planeRepresentation_->SetOrigin(o.data());
  planeRepresentation_->SetNormal(n.data());
  planeWidget_->InvokeEvent(vtkCommand::InteractionEvent, nullptr);
  planeWidget_->InvokeEvent(vtkCommand::EndInteractionEvent, nullptr);
  render();
  return true;
}

bool OsteotomyView3D::dragFragment(const QVariantList& matrix) {
  if (!boxWidget_->GetEnabled() || matrix.size() != 16) return false;
  vtkNew<vtkMatrix4x4> m;
  for (int k = 0; k < 16; ++k) m->SetElement(k / 4, k % 4, matrix[k].toDouble());
  vtkNew<vtkTransform> transform;
  transform->SetMatrix(m);
  boxWidget_->InvokeEvent(vtkCommand::StartInteractionEvent, nullptr);
  boxRepresentation_->SetTransform(transform);
  boxWidget_->InvokeEvent(vtkCommand::InteractionEvent, nullptr);
  boxWidget_->InvokeEvent(vtkCommand::EndInteractionEvent, nullptr);
  return true;
}

QPointF OsteotomyView3D::screenPosition(const QVariantList& point) const {
  Eigen::Vector3d x;
  if (!toVector(point, &x)) return {-1, -1};
  renderer_->SetWorldPoint(x[0], x[1], x[2], 1.0);
  renderer_->WorldToDisplay();
  double d[3];
  renderer_->GetDisplayPoint(d);
  const double ratio = view_->devicePixelRatioF();
  const int* size = window_->GetSize();
  return {d[0] / ratio, (size[1] - d[1]) / ratio};
}

QImage OsteotomyView3D::grabFrame() {
  window_->Render();
  return view_->grabFramebuffer();
}

}  // namespace reconsim::osteotomy
