#include "MuscleEditorWidget.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>

#include "reconsim/io/SegmentSurface.h"
#include "reconsim/model/MusclePath.h"
#include "reconsim/model/Units.h"
#include "reconsim/sdk/ModelSession.h"
#include "reconsim/surgery/AttachToBone.h"

namespace reconsim::muscle_editor {

namespace {
const char* const kAxisNames[3] = {"x", "y", "z"};

// The parameters the editor shows, in the order of parameterEdits_.
struct ParameterField {
  MuscleParameter parameter;
  const char* name;  // objectName suffix (the later dialect's keyword)
  const char* label;
  double scale;      // display units per SI unit
  const char* unit;  // of the API field (docs/glossary.md)
};
const ParameterField kParameters[5] = {
    {MuscleParameter::MaxForce, "max_force", "Peak force (N)", 1.0, "N"},
    {MuscleParameter::OptimalFiberLength, "optimal_fiber_length", "Optimal fiber length (mm)",
     kMillimetresPerMetre, "m"},
    {MuscleParameter::TendonSlackLength, "tendon_slack_length", "Tendon slack length (mm)",
     kMillimetresPerMetre, "m"},
    {MuscleParameter::PennationAngle, "pennation_angle", "Pennation angle (deg)",
     radians_to_degrees(1.0), "deg"},
    {MuscleParameter::Activation, "activation", "Activation (0 to 1)", 1.0, "no unit, 0 to 1"},
};

QString shown(double value) {
  return QString::number(value, 'g', 10);
}

bool readNumber(const QLineEdit* edit, double* value) {
  bool ok = false;
  const double v = edit->text().trimmed().toDouble(&ok);
  if (!ok || !std::isfinite(v)) return false;
  *value = v;
  return true;
}

double coordinateScale(const Coordinate& c) {
  return c.kind == CoordinateKind::Rotational ? radians_to_degrees(1.0) : kMillimetresPerMetre;
}
}  // namespace

MuscleEditorWidget::MuscleEditorWidget(sdk::ModelSession* session, QWidget* parent)
    : QWidget(parent), session_(session) {
  setObjectName(QStringLiteral("muscleEditor"));
  auto* layout = new QVBoxLayout(this);

  auto* choose = new QHBoxLayout;
  groupBox_ = new QComboBox(this);
  groupBox_->setObjectName(QStringLiteral("groupCombo"));
  groupBox_->setToolTip(tr("Muscle group"));
  choose->addWidget(groupBox_, 1);
  muscleBox_ = new QComboBox(this);
  muscleBox_->setObjectName(QStringLiteral("muscleCombo"));
  muscleBox_->setToolTip(tr("Muscle (or pick one in the model viewer)"));
  choose->addWidget(muscleBox_, 1);
  auto* restore = new QPushButton(tr("Restore"), this);
  restore->setObjectName(QStringLiteral("restoreMuscle"));
  restore->setToolTip(tr("Back to the muscle as loaded"));
  choose->addWidget(restore);
  layout->addLayout(choose);

  table_ = new QTableWidget(0, 5, this);
  table_->setObjectName(QStringLiteral("pointTable"));
  table_->setHorizontalHeaderLabels(
      {tr("Segment"), tr("x (mm)"), tr("y (mm)"), tr("z (mm)"), tr("Range")});
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  table_->setMinimumHeight(120);
  table_->setToolTip(tr("The path points, 1-based in Lua; positions in m (shown here in mm)"));
  layout->addWidget(table_, 1);

  // The current point: segment and position by typing.
  auto* point = new QGroupBox(tr("Point"), this);
  auto* pointGrid = new QGridLayout(point);
  pointGrid->addWidget(new QLabel(tr("Segment"), point), 0, 0);
  segmentBox_ = new QComboBox(point);
  segmentBox_->setObjectName(QStringLiteral("pointSegment"));
  segmentBox_->setToolTip(tr("The point's segment: moving it to another is a tendon transfer"));
  pointGrid->addWidget(segmentBox_, 0, 1, 1, 3);
  for (int k = 0; k < 3; ++k) {
    pointGrid->addWidget(new QLabel(QStringLiteral("%1 (mm)").arg(kAxisNames[k]), point), 1, 1 + k);
    positionEdits_[k] = new QLineEdit(point);
    positionEdits_[k]->setObjectName(QStringLiteral("point.%1").arg(kAxisNames[k]));
    positionEdits_[k]->setMinimumWidth(60);
    positionEdits_[k]->setToolTip(
        tr("Lua: m:move_point(muscle, index, {x, y, z}), in m (shown here in mm)"));
    pointGrid->addWidget(positionEdits_[k], 2, 1 + k);
    connect(positionEdits_[k], &QLineEdit::editingFinished, this,
            &MuscleEditorWidget::commitTypedPosition);
  }
  pointGrid->addWidget(new QLabel(tr("Step (mm)"), point), 3, 0);
  stepSize_ = new QDoubleSpinBox(point);
  stepSize_->setObjectName(QStringLiteral("stepSize"));
  stepSize_->setRange(0.01, 100.0);
  stepSize_->setDecimals(2);
  stepSize_->setValue(1.0);
  stepSize_->setToolTip(tr("The step of the +/- buttons, in mm"));
  pointGrid->addWidget(stepSize_, 4, 0);
  for (int k = 0; k < 3; ++k) {
    auto* steps = new QHBoxLayout;
    for (int direction : {-1, +1}) {
      auto* b = new QPushButton(
          QStringLiteral("%1%2").arg(direction < 0 ? "-" : "+").arg(kAxisNames[k]), point);
      b->setObjectName(
          QStringLiteral("step.%1%2").arg(kAxisNames[k]).arg(direction < 0 ? "-" : "+"));
      b->setToolTip(
          tr("Move the selected points by the step along %1 of their segments").arg(kAxisNames[k]));
      b->setMaximumWidth(40);
      connect(b, &QPushButton::clicked, this, [this, k, direction] { stepSelected(k, direction); });
      steps->addWidget(b);
    }
    pointGrid->addLayout(steps, 4, 1 + k);
  }
  auto* pointButtons = new QHBoxLayout;
  auto* add = new QPushButton(tr("Add point"), point);
  add->setObjectName(QStringLiteral("addPoint"));
  add->setToolTip(tr("A new point halfway to the next one"));
  auto* remove = new QPushButton(tr("Delete point"), point);
  remove->setObjectName(QStringLiteral("deletePoint"));
  attachButton_ = new QPushButton(tr("Attach to bone"), point);
  attachButton_->setObjectName(QStringLiteral("attachToBone"));
  attachButton_->setToolTip(tr("Move the point to the nearest place on its segment's bone"));
  pointButtons->addWidget(add);
  pointButtons->addWidget(remove);
  pointButtons->addWidget(attachButton_);
  pointGrid->addLayout(pointButtons, 5, 0, 1, 4);
  layout->addWidget(point);

  // The current point's range (a via point counts only inside it).
  auto* range = new QGroupBox(tr("Range"), this);
  auto* rangeLayout = new QGridLayout(range);
  rangeCoordinate_ = new QComboBox(range);
  rangeCoordinate_->setObjectName(QStringLiteral("rangeCoordinate"));
  rangeLayout->addWidget(rangeCoordinate_, 0, 0, 1, 2);
  rangeUnit_ = new QLabel(range);
  rangeLayout->addWidget(rangeUnit_, 0, 2);
  rangeMin_ = new QLineEdit(range);
  rangeMin_->setObjectName(QStringLiteral("rangeMin"));
  rangeMin_->setPlaceholderText(tr("min"));
  rangeMax_ = new QLineEdit(range);
  rangeMax_->setObjectName(QStringLiteral("rangeMax"));
  rangeMax_->setPlaceholderText(tr("max"));
  rangeLayout->addWidget(rangeMin_, 1, 0);
  rangeLayout->addWidget(rangeMax_, 1, 1);
  auto* setRangeButton = new QPushButton(tr("Set"), range);
  setRangeButton->setObjectName(QStringLiteral("setRange"));
  auto* clearRangeButton = new QPushButton(tr("Clear"), range);
  clearRangeButton->setObjectName(QStringLiteral("clearRange"));
  clearRangeButton->setToolTip(tr("Remove the range on this coordinate"));
  rangeLayout->addWidget(setRangeButton, 1, 2);
  rangeLayout->addWidget(clearRangeButton, 1, 3);
  layout->addWidget(range);

  auto* parameters = new QGroupBox(tr("Parameters"), this);
  auto* form = new QFormLayout(parameters);
  for (int i = 0; i < 5; ++i) {
    parameterEdits_[i] = new QLineEdit(parameters);
    parameterEdits_[i]->setObjectName(QStringLiteral("param.") + kParameters[i].name);
    // The label reads well; the tooltip names the field as scripts and files have it.
    const ParameterField& field = kParameters[i];
    parameterEdits_[i]->setToolTip(
        field.scale == 1.0 || field.parameter == MuscleParameter::PennationAngle
            ? tr("Lua: muscle.%1 (%2)").arg(field.name, field.unit)
            : tr("Lua: muscle.%1 (%2; shown here in mm)").arg(field.name, field.unit));
    form->addRow(tr(field.label), parameterEdits_[i]);
    connect(parameterEdits_[i], &QLineEdit::editingFinished, this,
            [this, i] { commitParameter(i); });
  }
  layout->addWidget(parameters);

  message_ = new QLabel(this);
  message_->setObjectName(QStringLiteral("muscleMessage"));
  message_->setWordWrap(true);
  message_->setStyleSheet(QStringLiteral("color: #b00020"));
  layout->addWidget(message_);

  connect(groupBox_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] {
    if (updating_) return;
    fillMuscleCombo();
    showMuscle();
  });
  connect(muscleBox_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] {
    if (updating_) return;
    message_->clear();
    showMuscle();
    const int m = currentMuscle();
    if (m >= 0 && m != session_->selectedMuscle()) session_->setSelection(m, -1);
  });
  connect(table_, &QTableWidget::itemSelectionChanged, this, &MuscleEditorWidget::onTableSelection);
  connect(segmentBox_, qOverload<int>(&QComboBox::activated), this,
          &MuscleEditorWidget::changeSegment);
  connect(rangeCoordinate_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] {
    if (!updating_) showPointFields();
  });
  connect(add, &QPushButton::clicked, this, &MuscleEditorWidget::addPoint);
  connect(remove, &QPushButton::clicked, this, &MuscleEditorWidget::deletePoint);
  connect(attachButton_, &QPushButton::clicked, this, &MuscleEditorWidget::attachToBone);
  connect(setRangeButton, &QPushButton::clicked, this, &MuscleEditorWidget::setRange);
  connect(clearRangeButton, &QPushButton::clicked, this, &MuscleEditorWidget::clearRange);
  connect(restore, &QPushButton::clicked, this, &MuscleEditorWidget::restoreMuscle);

  connect(session_, &sdk::ModelSession::modelChanged, this, &MuscleEditorWidget::onModelChanged);
  connect(session_, &sdk::ModelSession::selectionChanged, this,
          &MuscleEditorWidget::onSessionSelection);
  connect(session_, &sdk::ModelSession::modelClosed, this, [this] {
    if (!session_->hasModel()) rebuildLists();
  });
  rebuildLists();
}

int MuscleEditorWidget::currentMuscle() const {
  if (!session_->hasModel()) return -1;
  const int m = muscleBox_->currentData().toInt();
  return muscleBox_->currentIndex() >= 0 && m >= 0 &&
                 m < static_cast<int>(session_->model().muscles.size())
             ? m
             : -1;
}

int MuscleEditorWidget::currentPoint() const {
  const int m = currentMuscle();
  const int row = table_->currentRow();
  if (m < 0 || row < 0 || row >= static_cast<int>(session_->model().muscles[m].points.size())) {
    return -1;
  }
  return row;
}

std::vector<int> MuscleEditorWidget::selectedPoints() const {
  std::vector<int> rows;
  for (const QModelIndex& i : table_->selectionModel()->selectedRows()) rows.push_back(i.row());
  std::sort(rows.begin(), rows.end());
  return rows;
}

bool MuscleEditorWidget::selectMuscle(const QString& name) {
  if (!session_->hasModel()) return false;
  const int m = session_->model().find_muscle(name.toStdString());
  if (m < 0) return false;
  session_->setSelection(m, -1);
  onSessionSelection();  // also when it was selected already
  return currentMuscle() == m;
}

void MuscleEditorWidget::onModelChanged(const sdk::ModelChange& change) {
  using Kind = sdk::ModelChange::Kind;
  if (change.kind == Kind::Everything || change.kind == Kind::MuscleList) {
    rebuildLists();
  } else if (change.kind == Kind::Muscle && change.index == currentMuscle()) {
    showMuscle();
  } else if (change.kind != Kind::Muscle) {
    showPointFields();  // a coordinate's kind or range may be shown
  }
}

void MuscleEditorWidget::rebuildLists() {
  const QString group = groupBox_->currentText();
  const QString muscle = muscleBox_->currentText();
  updating_ = true;
  groupBox_->clear();
  segmentBox_->clear();
  rangeCoordinate_->clear();
  if (session_->hasModel()) {
    const Model& model = session_->model();
    groupBox_->addItem(tr("All muscles"), -1);
    for (int g = 0; g < static_cast<int>(model.groups.size()); ++g) {
      groupBox_->addItem(QString::fromStdString(model.groups[g].name), g);
    }
    const int keep = groupBox_->findText(group);
    groupBox_->setCurrentIndex(keep >= 0 ? keep : 0);
    for (const Segment& s : model.segments) segmentBox_->addItem(QString::fromStdString(s.name));
    for (const Coordinate& c : model.coordinates) {
      rangeCoordinate_->addItem(QString::fromStdString(c.name));
    }
  }
  updating_ = false;
  fillMuscleCombo();
  const int keep = muscleBox_->findText(muscle);
  if (keep >= 0) {
    updating_ = true;
    muscleBox_->setCurrentIndex(keep);
    updating_ = false;
  }
  showMuscle();
}

void MuscleEditorWidget::fillMuscleCombo() {
  const QString previous = muscleBox_->currentText();
  updating_ = true;
  muscleBox_->clear();
  if (session_->hasModel()) {
    const Model& model = session_->model();
    const int g = groupBox_->currentData().toInt();
    std::vector<int> members;
    if (g >= 0 && g < static_cast<int>(model.groups.size())) {
      members = model.groups[g].muscles;
    } else {
      for (int m = 0; m < static_cast<int>(model.muscles.size()); ++m) members.push_back(m);
    }
    for (int m : members) {
      if (m >= 0 && m < static_cast<int>(model.muscles.size()))
        muscleBox_->addItem(QString::fromStdString(model.muscles[m].name), m);
    }
    const int keep = muscleBox_->findText(previous);
    muscleBox_->setCurrentIndex(keep >= 0 ? keep : (muscleBox_->count() ? 0 : -1));
  }
  updating_ = false;
}

void MuscleEditorWidget::showMuscle() {
  const int m = currentMuscle();
  const int keepRow = m == shownMuscle_ ? table_->currentRow() : -1;
  shownMuscle_ = m;
  updating_ = true;
  table_->clearSelection();
  if (m < 0) {
    table_->setRowCount(0);
    for (QLineEdit* e : parameterEdits_) e->clear();
  } else {
    const Model& model = session_->model();
    const Muscle& muscle = model.muscles[m];
    table_->setRowCount(static_cast<int>(muscle.points.size()));
    for (int k = 0; k < static_cast<int>(muscle.points.size()); ++k) {
      const PathPoint& p = muscle.points[k];
      auto set = [&](int column, const QString& text) {
        QTableWidgetItem* item = table_->item(k, column);
        if (!item) {
          item = new QTableWidgetItem;
          table_->setItem(k, column, item);
        }
        item->setText(text);
      };
      set(0, QString::fromStdString(model.segments[p.segment].name));
      for (int a = 0; a < 3; ++a) {
        set(1 + a, QString::number(p.position[a] * kMillimetresPerMetre, 'f', 2));
      }
      QStringList ranges;
      for (const CoordinateRange& r : p.ranges) {
        const Coordinate& c = model.coordinates[r.coordinate];
        const double s = coordinateScale(c);
        ranges << QStringLiteral("%1 %2..%3")
                      .arg(QString::fromStdString(c.name), shown(r.min * s), shown(r.max * s));
      }
      set(4, ranges.join(QStringLiteral("; ")));
    }
    for (int i = 0; i < 5; ++i) {
      parameterEdits_[i]->setText(
          shown(model.parameter(m, kParameters[i].parameter) * kParameters[i].scale));
    }
    // The session's selected point, else the row shown before (an edit keeps it).
    int row = session_->selectedMuscle() == m ? session_->selectedPathPoint() : -1;
    if (row < 0 && keepRow < table_->rowCount()) row = keepRow;
    if (row >= 0 && row < table_->rowCount()) {
      table_->setCurrentCell(row, 0);
      table_->selectRow(row);
    }
  }
  updating_ = false;
  showPointFields();
}

void MuscleEditorWidget::showPointFields() {
  const int m = currentMuscle();
  const int k = currentPoint();
  const bool on = k >= 0;
  for (QLineEdit* e : positionEdits_) e->setEnabled(on);
  segmentBox_->setEnabled(on);
  attachButton_->setEnabled(on);
  if (!on) {
    for (QLineEdit* e : positionEdits_) e->clear();
    return;
  }
  const Model& model = session_->model();
  const PathPoint& p = model.muscles[m].points[k];
  updating_ = true;
  for (int a = 0; a < 3; ++a)
    positionEdits_[a]->setText(shown(p.position[a] * kMillimetresPerMetre));
  segmentBox_->setCurrentIndex(p.segment);
  const int c = rangeCoordinate_->currentIndex();
  if (c >= 0 && c < static_cast<int>(model.coordinates.size())) {
    const double s = coordinateScale(model.coordinates[c]);
    rangeUnit_->setText(model.coordinates[c].kind == CoordinateKind::Rotational ? tr("deg")
                                                                                : tr("mm"));
    rangeMin_->clear();
    rangeMax_->clear();
    for (const CoordinateRange& r : p.ranges) {
      if (r.coordinate != c) continue;
      rangeMin_->setText(shown(r.min * s));
      rangeMax_->setText(shown(r.max * s));
    }
  }
  updating_ = false;
}

void MuscleEditorWidget::onTableSelection() {
  if (updating_) return;
  const int m = currentMuscle();
  if (m < 0) return;
  const std::vector<int> rows = selectedPoints();
  int k = table_->currentRow();
  if (rows.size() == 1) k = rows[0];
  if (rows.empty()) k = -1;
  // The point the viewer highlights: the current one of the selection.
  if (session_->selectedMuscle() != m || session_->selectedPathPoint() != k) {
    session_->setSelection(m, k);
  }
  showPointFields();
}

void MuscleEditorWidget::onSessionSelection() {
  if (!session_->hasModel()) return;
  const int m = session_->selectedMuscle();
  if (m < 0) return;  // nothing selected elsewhere: keep showing this muscle
  if (m != currentMuscle()) {
    int i = muscleBox_->findData(m);
    if (i < 0) {
      updating_ = true;
      groupBox_->setCurrentIndex(0);  // all muscles
      updating_ = false;
      fillMuscleCombo();
      i = muscleBox_->findData(m);
    }
    updating_ = true;
    muscleBox_->setCurrentIndex(i);
    updating_ = false;
    message_->clear();
    showMuscle();
    return;
  }
  const int k = session_->selectedPathPoint();
  if (k >= 0 && k < table_->rowCount() && k != table_->currentRow()) {
    updating_ = true;
    table_->clearSelection();
    table_->setCurrentCell(k, 0);
    table_->selectRow(k);
    updating_ = false;
    showPointFields();
  }
}

bool MuscleEditorWidget::apply(const Operation& operation) {
  QString error;
  if (!session_->apply(operation, &error)) {
    showError(error);
    return false;
  }
  message_->clear();
  return true;
}

void MuscleEditorWidget::showError(const QString& message) {
  message_->setText(message);
  showMuscle();  // the fields show the model again
}

void MuscleEditorWidget::commitTypedPosition() {
  if (updating_) return;
  const int m = currentMuscle();
  const int k = currentPoint();
  if (k < 0) return;
  const PathPoint& p = session_->model().muscles[m].points[k];
  Eigen::Vector3d position;
  for (int a = 0; a < 3; ++a) {
    double typed = 0.0;
    if (!readNumber(positionEdits_[a], &typed)) {
      showError(tr("%1: \"%2\" is not a number").arg(kAxisNames[a], positionEdits_[a]->text()));
      return;
    }
    // A field left as shown keeps the exact value (the text may be rounded).
    position[a] = positionEdits_[a]->text().trimmed() == shown(p.position[a] * kMillimetresPerMetre)
                      ? p.position[a]
                      : typed / kMillimetresPerMetre;
  }
  if (position == p.position) return;  // editingFinished on a mere loss of focus
  apply(MovePathPoint{session_->model().muscles[m].name, k, position});
}

void MuscleEditorWidget::stepSelected(int axis, int direction) {
  const int m = currentMuscle();
  if (m < 0) return;
  std::vector<int> points = selectedPoints();
  if (points.empty() && currentPoint() >= 0) points.push_back(currentPoint());
  if (points.empty()) {
    showError(tr("Select a point to move"));
    return;
  }
  const double step = direction * stepSize_->value() / kMillimetresPerMetre;
  const std::string name = session_->model().muscles[m].name;
  for (int k : points) {
    Eigen::Vector3d position = session_->model().muscles[m].points[k].position;
    position[axis] += step;
    if (!apply(MovePathPoint{name, k, position})) return;
  }
  // Keep the moved points selected.
  updating_ = true;
  table_->clearSelection();
  table_->setSelectionMode(QAbstractItemView::MultiSelection);
  for (int k : points) table_->selectRow(k);
  table_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  updating_ = false;
}

void MuscleEditorWidget::changeSegment(int segment) {
  const int m = currentMuscle();
  const int k = currentPoint();
  if (k < 0 || segment < 0) return;
  if (session_->model().muscles[m].points[k].segment == segment) return;
  apply(SetPointSegment{session_->model().muscles[m].name, k,
                        session_->model().segments[segment].name});
}

void MuscleEditorWidget::addPoint() {
  const int m = currentMuscle();
  if (m < 0) return;
  const Model& model = session_->model();
  const Muscle& muscle = model.muscles[m];
  const int n = static_cast<int>(muscle.points.size());
  // Halfway between the current point and the next (the last: the one before), in
  // the current point's segment, placed where the two are now.
  int a = std::max(0, currentPoint());
  int b = a + 1;
  if (b >= n) {
    b = a;
    a = a - 1;
  }
  if (a < 0) return;
  const State& state = session_->state();
  const Eigen::Vector3d middle = 0.5 * (point_in_root(session_->model(), muscle.points[a], state) +
                                        point_in_root(session_->model(), muscle.points[b], state));
  const int segment = muscle.points[currentPoint() >= 0 ? currentPoint() : a].segment;
  const Eigen::Vector3d local = state.segment_to_root[segment].inverse().apply(middle);
  if (apply(AddPathPoint{muscle.name, b, model.segments[segment].name, local})) {
    session_->setSelection(m, b);
  }
}

void MuscleEditorWidget::deletePoint() {
  const int m = currentMuscle();
  const int k = currentPoint();
  if (k < 0) {
    showError(tr("Select a point to delete"));
    return;
  }
  if (apply(DeletePathPoint{session_->model().muscles[m].name, k})) {
    session_->setSelection(m, -1);
  }
}

void MuscleEditorWidget::attachToBone() {
  const int m = currentMuscle();
  const int k = currentPoint();
  if (k < 0) {
    showError(tr("Select a point to attach"));
    return;
  }
  const Model& model = session_->model();
  const PathPoint& point = model.muscles[m].points[k];
  Operation move;
  try {
    // Read when asked (a few bones, milliseconds): the files may have changed.
    const std::vector<BoneMesh> bones = read_segment_bones(
        model, point.segment, bone_folders(session_->modelFolder().toStdString(), model.bone_path));
    move = attach_point_to_bone(model, bones, model.muscles[m].name, k);
  } catch (const std::exception& error) {
    showError(tr("Cannot attach to the bone of %1: %2")
                  .arg(QString::fromStdString(model.segments[point.segment].name),
                       QString::fromUtf8(error.what())));
    return;
  }
  apply(move);
}

void MuscleEditorWidget::setRange() {
  const int m = currentMuscle();
  const int k = currentPoint();
  const int c = rangeCoordinate_->currentIndex();
  if (k < 0 || c < 0) {
    showError(tr("Select a point and a coordinate"));
    return;
  }
  const Coordinate& coordinate = session_->model().coordinates[c];
  double low = 0.0, high = 0.0;
  if (!readNumber(rangeMin_, &low) || !readNumber(rangeMax_, &high)) {
    showError(tr("The range needs two numbers (min and max)"));
    return;
  }
  const double s = coordinateScale(coordinate);
  apply(SetPointRange{session_->model().muscles[m].name, k, coordinate.name, low / s, high / s});
}

void MuscleEditorWidget::clearRange() {
  const int m = currentMuscle();
  const int k = currentPoint();
  const int c = rangeCoordinate_->currentIndex();
  if (k < 0 || c < 0) {
    showError(tr("Select a point and a coordinate"));
    return;
  }
  apply(
      ClearPointRange{session_->model().muscles[m].name, k, session_->model().coordinates[c].name});
}

void MuscleEditorWidget::commitParameter(int i) {
  if (updating_) return;
  const int m = currentMuscle();
  if (m < 0) return;
  const ParameterField& field = kParameters[i];
  const double current = session_->model().parameter(m, field.parameter);
  if (parameterEdits_[i]->text().trimmed() == shown(current * field.scale)) return;
  double typed = 0.0;
  if (!readNumber(parameterEdits_[i], &typed)) {
    showError(tr("%1: \"%2\" is not a number").arg(tr(field.label), parameterEdits_[i]->text()));
    return;
  }
  apply(
      SetMuscleParameter{session_->model().muscles[m].name, field.parameter, typed / field.scale});
}

void MuscleEditorWidget::restoreMuscle() {
  const int m = currentMuscle();
  if (m < 0) return;
  apply(RestoreMuscle{session_->model().muscles[m].name});
}

}  // namespace reconsim::muscle_editor
