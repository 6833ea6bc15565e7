#include "OsteotomyWidget.h"

#include <Eigen/Geometry>
#include <QComboBox>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "OsteotomyAnalysis.h"
#include "OsteotomyPreview.h"
#include "OsteotomyView3D.h"
#include "reconsim/io/BoneFile.h"
#include "reconsim/io/SegmentSurface.h"
#include "reconsim/model/Evaluation.h"
#include "reconsim/model/Kinematics.h"
#include "reconsim/model/Units.h"
#include "reconsim/sdk/ModelSession.h"
#include "reconsim/sdk/ToolWidgets.h"
#include "reconsim/surgery/Osteotomy.h"

namespace reconsim::osteotomy {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Below this (m, rad) a dragged motion is the box's rounding, not the user's.
constexpr double kDragRounding = 1e-12;
const char* const kAxisNames[3] = {"x", "y", "z"};

QString shown(double value) {
  return QString::number(value, 'g', 10);
}

// Three fields x, y, z named `<prefix>.x` ... in a row of `grid`.
// `tip` names the field as m:osteotomy{...} takes it (docs/glossary.md).
void addTriple(QGridLayout* grid, int row, const QString& label, const QString& prefix,
               std::array<QLineEdit*, 3>& edits, QWidget* parent, const QString& tip) {
  grid->addWidget(new QLabel(label, parent), row, 0);
  for (int k = 0; k < 3; ++k) {
    edits[k] = new QLineEdit(parent);
    edits[k]->setToolTip(tip);
    edits[k]->setObjectName(prefix + QStringLiteral(".") + kAxisNames[k]);
    edits[k]->setPlaceholderText(QString::fromLatin1(kAxisNames[k]));
    edits[k]->setMinimumWidth(40);
    grid->addWidget(edits[k], row, 1 + k);
  }
}

void setTriple(const std::array<QLineEdit*, 3>& edits, const Eigen::Vector3d& v, double scale) {
  for (int k = 0; k < 3; ++k) edits[k]->setText(shown(v[k] * scale));
}

// The fields as a vector divided by `scale` (display units per SI unit).
bool readTriple(const std::array<QLineEdit*, 3>& edits, double scale, const QString& what,
                Eigen::Vector3d* v, QString* error) {
  for (int k = 0; k < 3; ++k) {
    bool ok = false;
    const double typed = edits[k]->text().trimmed().toDouble(&ok);
    if (!ok || !std::isfinite(typed)) {
      if (error) {
        *error = QObject::tr("%1 %2: \"%3\" is not a number")
                     .arg(what, QString::fromLatin1(kAxisNames[k]), edits[k]->text());
      }
      return false;
    }
    (*v)[k] = typed / scale;
  }
  return true;
}

bool sameText(const std::array<QLineEdit*, 3>& a, const std::array<QLineEdit*, 3>& b) {
  for (int k = 0; k < 3; ++k) {
    if (a[k]->text().trimmed() != b[k]->text().trimmed()) return false;
  }
  return true;
}

// Where the osteotomy puts a point of the moving side: x' = R (x - pivot) + pivot + t.
Eigen::Isometry3d repositioning(const Osteotomy& op) {
  Eigen::Isometry3d moved = Eigen::Isometry3d::Identity();
  if (op.axis.norm() > 0.0) {
    moved.linear() = Eigen::AngleAxisd(op.angle, op.axis.normalized()).toRotationMatrix();
  }
  moved.translation() = op.pivot - moved.linear() * op.pivot + op.translation;
  return moved;
}

QString formatMoment(double value) {
  return std::isfinite(value) ? QString::number(value, 'f', 2) : QStringLiteral("-");
}
}  // namespace

OsteotomyWidget::OsteotomyWidget(sdk::ModelSession* session, QWidget* parent)
    : QWidget(parent), session_(session), momentBefore_(kNaN), momentAfter_(kNaN) {
  setObjectName(QStringLiteral("osteotomyTool"));
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(buildBonePicker());
  layout->addWidget(buildPlaneFields());
  layout->addWidget(buildRepositionFields());
  view3d_ = new OsteotomyView3D(this);
  layout->addWidget(view3d_, 2);
  preview_ = new OsteotomyPreview(this);
  preview_->setObjectName(QStringLiteral("osteotomyPreview"));
  layout->addWidget(preview_);
  applyButton_ = new QPushButton(tr("Apply osteotomy"), this);
  applyButton_->setObjectName(QStringLiteral("applyOsteotomy"));
  applyButton_->setToolTip(tr("Cut and reposition (one undoable edit)"));
  layout->addWidget(applyButton_);
  message_ = sdk::newErrorLabel(QStringLiteral("osteotomyMessage"), this);
  layout->addWidget(message_);
  layout->addWidget(buildEffectPanel(), 1);

  connectFields();
  connectSession();

  // A sensible start: no repositioning, a rotation about the plane's normal.
  updating_ = true;
  setTriple(translationEdits_, Eigen::Vector3d::Zero(), 1.0);
  angleEdit_->setText(QStringLiteral("0"));
  updating_ = false;
  rebuildLists();
}

QLayout* OsteotomyWidget::buildBonePicker() {
  auto* bone = new QHBoxLayout;
  bone->addWidget(new QLabel(tr("Bone"), this));
  segmentBox_ = new QComboBox(this);
  segmentBox_->setObjectName(QStringLiteral("osteotomySegment"));
  segmentBox_->setToolTip(tr("The segment to cut (Lua: m:osteotomy{segment = ...})"));
  bone->addWidget(segmentBox_, 1);
  auto* place = new QPushButton(tr("Center plane"), this);
  place->setObjectName(QStringLiteral("centerPlane"));
  place->setToolTip(tr("Put the plane halfway between the bone's joints, across the bone"));
  bone->addWidget(place);
  connect(place, &QPushButton::clicked, this, [this] {
    placeDefaultPlane();
    refresh();
  });
  return bone;
}

// The cutting plane, in the bone's frame, the side that moves and what moves with it.
QGroupBox* OsteotomyWidget::buildPlaneFields() {
  auto* plane = new QGroupBox(tr("Cutting plane (segment frame)"), this);
  auto* planeGrid = new QGridLayout(plane);
  addTriple(planeGrid, 0, tr("Point (mm)"), QStringLiteral("plane.point"), pointEdits_, plane,
            tr("Lua: point = {x, y, z}, in m (shown here in mm)"));
  addTriple(planeGrid, 1, tr("Normal"), QStringLiteral("plane.normal"), normalEdits_, plane,
            tr("Lua: normal = {x, y, z} (any length but zero)"));
  planeGrid->addWidget(new QLabel(tr("Moving"), plane), 2, 0);
  movingBox_ = new QComboBox(plane);
  movingBox_->setObjectName(QStringLiteral("movingSide"));
  movingBox_->addItem(tr("Distal fragment"), static_cast<int>(Osteotomy::Moving::Distal));
  movingBox_->addItem(tr("Proximal fragment"), static_cast<int>(Osteotomy::Moving::Proximal));
  movingBox_->setToolTip(
      tr("Distal: the fragment carrying the joints away from the model's root (the leg below "
         "a femoral cut). Lua: moving = \"distal\" or \"proximal\""));
  planeGrid->addWidget(movingBox_, 2, 1, 1, 3);
  planLabel_ = new QLabel(plane);
  planLabel_->setObjectName(QStringLiteral("osteotomyPlan"));
  planLabel_->setWordWrap(true);
  planeGrid->addWidget(planLabel_, 3, 0, 1, 4);
  return plane;
}

// The repositioning of the moving fragment.
QGroupBox* OsteotomyWidget::buildRepositionFields() {
  auto* move = new QGroupBox(tr("Reposition the fragment (segment frame)"), this);
  auto* moveGrid = new QGridLayout(move);
  addTriple(moveGrid, 0, tr("Translate (mm)"), QStringLiteral("translate"), translationEdits_, move,
            tr("Lua: translate = {x, y, z}, in m (shown here in mm)"));
  addTriple(moveGrid, 1, tr("Rotation axis"), QStringLiteral("rotate.axis"), axisEdits_, move,
            tr("Lua: rotate = {axis = {x, y, z}, ...}"));
  moveGrid->addWidget(new QLabel(tr("Angle (deg)"), move), 2, 0);
  angleEdit_ = new QLineEdit(move);
  angleEdit_->setObjectName(QStringLiteral("rotate.angle"));
  angleEdit_->setMinimumWidth(40);
  angleEdit_->setToolTip(tr("Lua: rotate = {angle = ..., ...}, in deg"));
  moveGrid->addWidget(angleEdit_, 2, 1);
  addTriple(moveGrid, 3, tr("Pivot (mm)"), QStringLiteral("rotate.pivot"), pivotEdits_, move,
            tr("Lua: rotate = {pivot = {x, y, z}, ...}, in m (shown here in mm)"));
  return move;
}

// The live panel: before (the model as it is) and after (a copy with the cut).
QGroupBox* OsteotomyWidget::buildEffectPanel() {
  auto* effect = new QGroupBox(tr("Effect at the current pose"), this);
  auto* effectLayout = new QVBoxLayout(effect);
  auto* choose = new QHBoxLayout;
  groupBox_ = new QComboBox(effect);
  groupBox_->setObjectName(QStringLiteral("effectGroup"));
  groupBox_->setToolTip(tr("Muscle group"));
  choose->addWidget(groupBox_, 1);
  coordinateBox_ = new QComboBox(effect);
  coordinateBox_->setObjectName(QStringLiteral("effectCoordinate"));
  coordinateBox_->setToolTip(tr("The coordinate the moment is about"));
  choose->addWidget(coordinateBox_, 1);
  effectLayout->addLayout(choose);
  momentLabel_ = new QLabel(effect);
  momentLabel_->setObjectName(QStringLiteral("effectMoment"));
  momentLabel_->setWordWrap(true);
  effectLayout->addWidget(momentLabel_);
  lengthTable_ = new QTableWidget(0, 4, effect);
  lengthTable_->setObjectName(QStringLiteral("lengthTable"));
  lengthTable_->setHorizontalHeaderLabels(
      {tr("Muscle"), tr("Before (mm)"), tr("After (mm)"), tr("Change (mm)")});
  lengthTable_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  lengthTable_->horizontalHeader()->setStretchLastSection(true);
  lengthTable_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  lengthTable_->verticalHeader()->hide();
  lengthTable_->setMinimumHeight(100);
  effectLayout->addWidget(lengthTable_, 1);
  return effect;
}

// Every field and menu refreshes the plan, the previews and the panel.
void OsteotomyWidget::connectFields() {
  for (auto* edits : {&pointEdits_, &normalEdits_, &translationEdits_, &axisEdits_, &pivotEdits_}) {
    for (QLineEdit* e : *edits) {
      connect(e, &QLineEdit::textChanged, this, [this] {
        if (!updating_) refresh();
      });
    }
  }
  connect(angleEdit_, &QLineEdit::textChanged, this, [this] {
    if (!updating_) refresh();
  });
  connect(movingBox_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] {
    if (!updating_) refresh();
  });
  connect(segmentBox_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] {
    if (updating_) return;
    message_->clear();
    placeDefaultPlane();
    loadBones();
    refresh();
  });
  connect(view3d_, &OsteotomyView3D::planeDragged, this, &OsteotomyWidget::typeDraggedPlane);
  connect(view3d_, &OsteotomyView3D::fragmentDragged, this,
          &OsteotomyWidget::typeDraggedFragment);
  connect(groupBox_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] {
    if (updating_) return;
    chooseGroup();
    refresh();
  });
  connect(coordinateBox_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] {
    if (!updating_) refresh();
  });
  connect(applyButton_, &QPushButton::clicked, this, &OsteotomyWidget::applyOsteotomy);
}

void OsteotomyWidget::connectSession() {
  connect(session_, &sdk::ModelSession::modelChanged, this, &OsteotomyWidget::onModelChanged);
  connect(session_, &sdk::ModelSession::poseChanged, this, &OsteotomyWidget::refresh);
  connect(session_, &sdk::ModelSession::modelClosed, this, [this] {
    if (!session_->hasModel()) rebuildLists();
  });
}

void OsteotomyWidget::onModelChanged(const sdk::ModelChange& change) {
  using Kind = sdk::ModelChange::Kind;
  // An osteotomy (or its undo) adds or removes segments; another document has others.
  if (change.kind == Kind::Everything || change.kind == Kind::MuscleList) {
    rebuildLists();
  } else {
    refresh();
  }
}

void OsteotomyWidget::rebuildLists() {
  const QString segment = segmentBox_->currentText();
  const QString group = groupBox_->currentText();
  const QString coordinate = coordinateBox_->currentText();
  updating_ = true;
  segmentBox_->clear();
  groupBox_->clear();
  coordinateBox_->clear();
  if (session_->hasModel()) {
    const Model& model = session_->model();
    for (const Segment& s : model.segments) segmentBox_->addItem(QString::fromStdString(s.name));
    groupBox_->addItem(tr("All muscles"), -1);
    for (int g = 0; g < static_cast<int>(model.groups.size()); ++g) {
      groupBox_->addItem(QString::fromStdString(model.groups[g].name), g);
    }
    for (const Coordinate& c : model.coordinates) {
      coordinateBox_->addItem(QString::fromStdString(c.name));
    }
  }
  const int keepGroup = groupBox_->findText(group);
  groupBox_->setCurrentIndex(keepGroup >= 0 ? keepGroup : (groupBox_->count() > 1 ? 1 : 0));
  const int keepCoordinate = coordinateBox_->findText(coordinate);
  if (keepCoordinate >= 0) coordinateBox_->setCurrentIndex(keepCoordinate);
  updating_ = false;
  if (keepCoordinate < 0) chooseGroup();
  const int keepSegment = segmentBox_->findText(segment);
  if (keepSegment >= 0) {
    // The same bone (an edit, or the undo of the cut): the typed plane stays.
    updating_ = true;
    segmentBox_->setCurrentIndex(keepSegment);
    updating_ = false;
  } else {
    placeDefaultPlane();
  }
  loadBones();
  refresh();
}

void OsteotomyWidget::loadBones() {
  const int s = segmentBox_->currentIndex();
  if (!session_->hasModel() || s < 0) {
    view3d_->clear();
    view3d_->setNote(QString());
    return;
  }
  const Model& model = session_->model();
  const std::vector<std::string> folders =
      bone_folders(session_->modelFolder().toStdString(), model.bone_path);
  std::vector<BoneMesh> bones;
  QStringList problems;
  const Segment& segment = model.segments[s];
  for (std::size_t b = 0; b < segment.bone_files.size(); ++b) {
    const std::string& bone = segment.bone_files[b];
    // An osteotomy's fragments are in the model until it is saved.
    if (const auto made = model.made_bones.find(bone); made != model.made_bones.end()) {
      bones.push_back(*made->second);
      scale_bone_mesh(bones.back(), segment.bone_scale(b));
      continue;
    }
    try {
      const std::string path = find_simm_bone_file(folders, bone);
      if (path.empty()) {
        problems << tr("bone file %1 not found").arg(QString::fromStdString(bone));
        continue;
      }
      bones.push_back(read_bone_file(path));
      scale_bone_mesh(bones.back(), segment.bone_scale(b));
    } catch (const std::exception& error) {  // ParseError: the file and line
      problems << QString::fromUtf8(error.what());
    }
  }
  view3d_->setBones(std::move(bones));
  view3d_->setNote(problems.isEmpty() ? QString()
                                      : tr("Drawn without: %1").arg(problems.join("; ")));
}

void OsteotomyWidget::chooseGroup() {
  // The coordinate the group's name stands for (hip_abd: hip_adduction), if any.
  if (!session_->hasModel()) return;
  const int g = groupBox_->currentData().toInt();
  const Model& model = session_->model();
  if (g < 0 || g >= static_cast<int>(model.groups.size())) return;
  int coordinate = -1;
  int sign = 0;
  if (group_direction(model, model.groups[g].name, coordinate, sign)) {
    updating_ = true;
    coordinateBox_->setCurrentIndex(coordinate);
    updating_ = false;
  }
}

void OsteotomyWidget::placeDefaultPlane() {
  const int s = segmentBox_->currentIndex();
  if (!session_->hasModel() || s < 0) return;
  const Model& model = session_->model();
  // The origins of the joints toward and away from the root, in the bone's frame, at
  // the default pose, as plan_osteotomy takes them: the child frame's origin when the
  // bone is the joint's parent, the bone's own origin when it is the child.
  std::optional<Eigen::Vector3d> proximal;
  std::optional<Eigen::Vector3d> distal;
  try {
    const State state(model);
    auto origin = [&](int j) -> Eigen::Vector3d {
      const Joint& joint = model.joints[j];
      if (joint.parent == s) return joint_transform(model, joint, state).translation;
      return Eigen::Vector3d::Zero();
    };
    for (const KinematicStep& step : state.walk) {
      if (step.to_segment == s) proximal = origin(step.joint);
      if (step.from_segment == s && !distal) distal = origin(step.joint);
    }
  } catch (const std::exception&) {
    return;  // a model whose joints cannot be walked: nothing sensible to offer
  }
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitY();
  if (proximal && distal && (*distal - *proximal).norm() > 0.0) {
    point = (*proximal + *distal) / 2.0;
    normal = (*distal - *proximal).normalized();
  }
  updating_ = true;
  setTriple(pointEdits_, point, kMillimetresPerMetre);
  setTriple(normalEdits_, normal, 1.0);
  setTriple(axisEdits_, normal, 1.0);
  setTriple(pivotEdits_, point, kMillimetresPerMetre);
  updating_ = false;
}

std::optional<Osteotomy> OsteotomyWidget::typedOsteotomy(QString* error) const {
  if (!session_->hasModel() || segmentBox_->currentIndex() < 0) {
    if (error) *error = tr("Choose a bone to cut");
    return std::nullopt;
  }
  Osteotomy op;
  op.segment = segmentBox_->currentText().toStdString();
  op.moving = static_cast<Osteotomy::Moving>(movingBox_->currentData().toInt());
  if (!readTriple(pointEdits_, kMillimetresPerMetre, tr("Plane point"), &op.point, error) ||
      !readTriple(normalEdits_, 1.0, tr("Plane normal"), &op.normal, error) ||
      !readTriple(translationEdits_, kMillimetresPerMetre, tr("Translation"), &op.translation,
                  error) ||
      !readTriple(axisEdits_, 1.0, tr("Rotation axis"), &op.axis, error) ||
      !readTriple(pivotEdits_, kMillimetresPerMetre, tr("Pivot"), &op.pivot, error)) {
    return std::nullopt;
  }
  bool ok = false;
  const double degrees = angleEdit_->text().trimmed().toDouble(&ok);
  if (!ok || !std::isfinite(degrees)) {
    if (error) *error = tr("Angle: \"%1\" is not a number").arg(angleEdit_->text());
    return std::nullopt;
  }
  op.angle = degrees_to_radians(degrees);
  return op;
}

void OsteotomyWidget::refresh() {
  QString error;
  const std::optional<Osteotomy> op = typedOsteotomy(&error);
  if (!op) {
    planLabel_->setText(error);
    preview_->clear();
    refreshView3D(op, error);
    clearEffect();
    return;
  }
  try {
    const MovingSide side = moving_side(session_->model(), *op);
    QStringList joints;
    for (const std::string& j : side.joints) joints << QString::fromStdString(j);
    QString moves = tr("Moves: joints %1; %2 path points of %3 muscles")
                        .arg(joints.isEmpty() ? tr("none") : joints.join(QStringLiteral(", ")))
                        .arg(side.path_points)
                        .arg(side.muscles);
    if (!side.wrap_objects.empty()) {
      QStringList wraps;
      for (const std::string& w : side.wrap_objects) wraps << QString::fromStdString(w);
      moves += tr("; wrap objects %1").arg(wraps.join(QStringLiteral(", ")));
    }
    planLabel_->setText(moves);
    preview_->setOsteotomy(session_->model(), *op);
    refreshView3D(op, QString());
    refreshEffect(*op);
  } catch (const std::exception& e) {  // the operation's message (std::invalid_argument)
    planLabel_->setText(tr("Cannot cut: %1").arg(QString::fromUtf8(e.what())));
    preview_->clear();
    refreshView3D(std::nullopt, planLabel_->text());
    clearEffect();
  }
}

void OsteotomyWidget::refreshView3D(const std::optional<Osteotomy>& op, const QString& whyNot) {
  // The plane widget shows the typed plane whenever it reads, so that a plane the
  // operation refuses can be dragged to one it accepts.
  Eigen::Vector3d point, normal;
  if (readTriple(pointEdits_, kMillimetresPerMetre, QString(), &point, nullptr) &&
      readTriple(normalEdits_, 1.0, QString(), &normal, nullptr)) {
    view3d_->setPlane(point, normal);
  } else {
    view3d_->setPlane(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());  // none
  }
  if (!op) {
    view3d_->showUncut(whyNot);
    return;
  }
  const OsteotomyPlan plan = plan_osteotomy(session_->model(), *op);  // accepted by the caller
  view3d_->showCut(plan.moving_side > 0.0, repositioning(*op));
}

void OsteotomyWidget::typeDraggedPlane(const Eigen::Vector3d& point,
                                       const Eigen::Vector3d& normal) {
  // The pivot and the rotation axis go with the plane while they are on it (as the
  // default places them: the pivot at the plane's point, the axis along its normal).
  const bool pivotOnPlane = sameText(pivotEdits_, pointEdits_);
  const bool axisAlongNormal = sameText(axisEdits_, normalEdits_);
  updating_ = true;
  setTriple(pointEdits_, point, kMillimetresPerMetre);
  setTriple(normalEdits_, normal, 1.0);
  if (pivotOnPlane) setTriple(pivotEdits_, point, kMillimetresPerMetre);
  if (axisAlongNormal) setTriple(axisEdits_, normal, 1.0);
  updating_ = false;
  refresh();
}

void OsteotomyWidget::typeDraggedFragment(const Eigen::Isometry3d& moved) {
  // x' = R (x - p) + p + t about the typed pivot p: R is the drag's rotation and
  // t = x'(p) - p. The axis keeps the typed axis's sense (the angle takes the sign).
  Eigen::Vector3d pivot, axis;
  if (!readTriple(pivotEdits_, kMillimetresPerMetre, QString(), &pivot, nullptr)) return;
  if (!readTriple(axisEdits_, 1.0, QString(), &axis, nullptr)) axis = Eigen::Vector3d::Zero();
  const Eigen::Matrix3d rotation = moved.linear();
  Eigen::Vector3d translation = moved * pivot - pivot;
  // What a drag leaves of rounding (a box moved without turning) is no motion.
  for (int k = 0; k < 3; ++k) {
    if (std::abs(translation[k]) < kDragRounding) translation[k] = 0.0;
  }
  Eigen::AngleAxisd turn(rotation);
  double angle = turn.angle();
  Eigen::Vector3d unit = turn.axis();
  if (angle < kDragRounding) {  // no turn: the axis stays as typed
    angle = 0.0;
    if (axis.norm() > 0.0) unit = axis.normalized();
  }
  if (unit.dot(axis) < 0.0) {
    unit = -unit;
    angle = -angle;
  }
  updating_ = true;
  setTriple(translationEdits_, translation, kMillimetresPerMetre);
  setTriple(axisEdits_, unit, 1.0);
  angleEdit_->setText(shown(radians_to_degrees(angle)));
  updating_ = false;
  refresh();
}

void OsteotomyWidget::clearEffect() {
  momentBefore_ = momentAfter_ = kNaN;
  momentLabel_->setText(tr("Moment: -"));
  lengthTable_->setRowCount(0);
}

void OsteotomyWidget::refreshEffect(const Osteotomy& op) {
  const Model& model = session_->model();
  std::vector<int> muscles;
  const int g = groupBox_->currentData().toInt();
  if (g >= 0 && g < static_cast<int>(model.groups.size())) {
    muscles = model.groups[g].muscles;
  } else {
    for (int m = 0; m < static_cast<int>(model.muscles.size()); ++m) muscles.push_back(m);
  }
  const int coordinate = coordinateBox_->currentIndex();
  const OsteotomyEffect effect =
      osteotomy_effect(model, session_->state(), op, muscles, coordinate);
  if (coordinate >= 0) {
    momentBefore_ = effect.moment_before;
    momentAfter_ = effect.moment_after;
    momentLabel_->setText(tr("Moment about %1: before %2 N m, after %3 N m")
                              .arg(coordinateBox_->currentText(), formatMoment(momentBefore_),
                                   formatMoment(momentAfter_)));
  } else {
    momentBefore_ = momentAfter_ = kNaN;
    momentLabel_->setText(tr("Moment: choose a coordinate"));
  }
  lengthTable_->setRowCount(static_cast<int>(effect.lengths.size()));
  for (int row = 0; row < static_cast<int>(effect.lengths.size()); ++row) {
    const MuscleLengthChange& l = effect.lengths[row];
    const QString texts[4] = {QString::fromStdString(model.muscles[l.muscle].name),
                              QString::number(l.before * kMillimetresPerMetre, 'f', 2),
                              QString::number(l.after * kMillimetresPerMetre, 'f', 2),
                              QString::number((l.after - l.before) * kMillimetresPerMetre, 'f', 2)};
    for (int column = 0; column < 4; ++column) {
      QTableWidgetItem* item = lengthTable_->item(row, column);
      if (!item) {
        item = new QTableWidgetItem;
        lengthTable_->setItem(row, column, item);
      }
      item->setText(texts[column]);
      // The exact change, for a reader of the table that wants more than 2 decimals.
      item->setData(Qt::UserRole, l.after - l.before);
    }
  }
}

double OsteotomyWidget::lengthChange(const QString& muscle) const {
  for (int row = 0; row < lengthTable_->rowCount(); ++row) {
    const QTableWidgetItem* name = lengthTable_->item(row, 0);
    if (name && name->text() == muscle)
      return lengthTable_->item(row, 3)->data(Qt::UserRole).toDouble();
  }
  return kNaN;
}

void OsteotomyWidget::applyOsteotomy() {
  QString error;
  const std::optional<Osteotomy> op = typedOsteotomy(&error);
  if (!op) {
    message_->setText(error);
    return;
  }
  sdk::applyOrReport(session_, *op, message_);
}

}  // namespace reconsim::osteotomy
