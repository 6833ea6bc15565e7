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
#include <optional>

#include "reconsim/sdk/ModelSession.h"
#include "reconsim/sdk/ToolWidgets.h"

namespace reconsim::muscle_editor {

namespace {
const char* const kAxisNames[3] = {"x", "y", "z"};
}  // namespace

MuscleEditorWidget::MuscleEditorWidget(sdk::ModelSession* session, QWidget* parent)
    : QWidget(parent), session_(session) {
  setObjectName(QStringLiteral("muscleEditor"));
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(buildMusclePicker());
  layout->addWidget(buildPointTable(), 1);
  layout->addWidget(buildPointControls());
  layout->addWidget(buildRangeControls());
  layout->addWidget(buildParameterFields());
  layout->addWidget(buildWrapControls());
  message_ = sdk::newErrorLabel(QStringLiteral("muscleMessage"), this);
  layout->addWidget(message_);

  connectChoosers();
  connectSession();
  rebuildLists();
}

QLayout* MuscleEditorWidget::buildMusclePicker() {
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
  connect(restore, &QPushButton::clicked, this, &MuscleEditorWidget::restoreMuscle);
  return choose;
}

QTableWidget* MuscleEditorWidget::buildPointTable() {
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
  return table_;
}

// The current point: segment and position by typing, steps, add, delete, attach.
QGroupBox* MuscleEditorWidget::buildPointControls() {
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
  addStepButtons(pointGrid, point);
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
  connect(add, &QPushButton::clicked, this, &MuscleEditorWidget::addPoint);
  connect(remove, &QPushButton::clicked, this, &MuscleEditorWidget::deletePoint);
  connect(attachButton_, &QPushButton::clicked, this, &MuscleEditorWidget::attachToBone);
  return point;
}

// The step size and a - and + button per axis (rows 3 and 4 of the point's grid).
void MuscleEditorWidget::addStepButtons(QGridLayout* pointGrid, QWidget* point) {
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
}

// The current point's range (a via point counts only inside it).
QGroupBox* MuscleEditorWidget::buildRangeControls() {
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
  connect(setRangeButton, &QPushButton::clicked, this, &MuscleEditorWidget::setRange);
  connect(clearRangeButton, &QPushButton::clicked, this, &MuscleEditorWidget::clearRange);
  return range;
}

QGroupBox* MuscleEditorWidget::buildParameterFields() {
  auto* parameters = new QGroupBox(tr("Parameters"), this);
  auto* form = new QFormLayout(parameters);
  for (int i = 0; i < MuscleEditorLogic::kParameterCount; ++i) {
    parameterEdits_[i] = new QLineEdit(parameters);
    parameterEdits_[i]->setObjectName(QStringLiteral("param.") +
                                      MuscleEditorLogic::parameterFields()[i].name);
    // The label reads well; the tooltip names the field as scripts and files have it.
    parameterEdits_[i]->setToolTip(MuscleEditorLogic::parameterToolTip(i));
    form->addRow(MuscleEditorLogic::parameterLabel(i), parameterEdits_[i]);
    connect(parameterEdits_[i], &QLineEdit::editingFinished, this,
            [this, i] { commitParameter(i); });
  }
  return parameters;
}

// The wrap surfaces the path may pass over, in order, and adding or removing one.
QGroupBox* MuscleEditorWidget::buildWrapControls() {
  auto* wraps = new QGroupBox(tr("Wraps"), this);
  auto* grid = new QGridLayout(wraps);
  wrapTable_ = new QTableWidget(0, 4, wraps);
  wrapTable_->setObjectName(QStringLiteral("wrapTable"));
  wrapTable_->setHorizontalHeaderLabels({tr("Wrap object"), tr("Shape"), tr("Method"), tr("Range")});
  wrapTable_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  wrapTable_->horizontalHeader()->setStretchLastSection(true);
  wrapTable_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  wrapTable_->setSelectionBehavior(QAbstractItemView::SelectRows);
  wrapTable_->setSelectionMode(QAbstractItemView::SingleSelection);
  wrapTable_->setMaximumHeight(110);
  wrapTable_->setToolTip(tr("Lua: muscle:wraps(); the range is of 1-based path points"));
  grid->addWidget(wrapTable_, 0, 0, 1, 4);
  wrapObject_ = new QComboBox(wraps);
  wrapObject_->setObjectName(QStringLiteral("wrapObject"));
  wrapObject_->setToolTip(tr("A wrap object of the model the muscle does not wrap over yet"));
  grid->addWidget(wrapObject_, 1, 0, 1, 2);
  wrapMethod_ = new QComboBox(wraps);
  wrapMethod_->setObjectName(QStringLiteral("wrapMethod"));
  wrapMethod_->addItems({QStringLiteral("hybrid"), QStringLiteral("midpoint"),
                         QStringLiteral("axial")});
  wrapMethod_->setToolTip(tr("How the path wraps over an ellipsoid (Lua: method)"));
  grid->addWidget(wrapMethod_, 1, 2, 1, 2);
  wrapFirst_ = new QLineEdit(wraps);
  wrapFirst_->setObjectName(QStringLiteral("wrapFirst"));
  wrapFirst_->setPlaceholderText(tr("first point"));
  wrapFirst_->setToolTip(tr("The first path point the wrap may act from (empty: the path's start)"));
  wrapLast_ = new QLineEdit(wraps);
  wrapLast_->setObjectName(QStringLiteral("wrapLast"));
  wrapLast_->setPlaceholderText(tr("last point"));
  wrapLast_->setToolTip(tr("The last path point the wrap may act to (empty: the path's end)"));
  grid->addWidget(wrapFirst_, 2, 0);
  grid->addWidget(wrapLast_, 2, 1);
  auto* add = new QPushButton(tr("Add wrap"), wraps);
  add->setObjectName(QStringLiteral("addWrap"));
  add->setToolTip(tr("Lua: m:add_wrap(muscle, {object =, method =, range =})"));
  auto* remove = new QPushButton(tr("Remove wrap"), wraps);
  remove->setObjectName(QStringLiteral("removeWrap"));
  remove->setToolTip(tr("Lua: m:remove_wrap(muscle, object)"));
  grid->addWidget(add, 2, 2);
  grid->addWidget(remove, 2, 3);
  connect(add, &QPushButton::clicked, this, &MuscleEditorWidget::addWrap);
  connect(remove, &QPushButton::clicked, this, &MuscleEditorWidget::removeWrap);
  return wraps;
}

void MuscleEditorWidget::showWraps() {
  const int m = currentMuscle();
  wrapObject_->clear();
  if (m < 0) {
    wrapTable_->setRowCount(0);
    return;
  }
  const MuscleEditorLogic muscle = logic();
  wrapTable_->setRowCount(muscle.wrapCount());
  for (int w = 0; w < muscle.wrapCount(); ++w) {
    const std::array<QString, 4> row = muscle.wrapRow(w);
    for (int column = 0; column < 4; ++column) {
      QTableWidgetItem* item = wrapTable_->item(w, column);
      if (!item) {
        item = new QTableWidgetItem;
        wrapTable_->setItem(w, column, item);
      }
      item->setText(row[column]);
    }
  }
  for (int o : muscle.wrapObjectsToAdd()) {
    wrapObject_->addItem(QString::fromStdString(session_->model().wrap_objects[o].name), o);
  }
}

void MuscleEditorWidget::addWrap() {
  if (currentMuscle() < 0) return;
  QString error;
  const int object = wrapObject_->currentIndex() >= 0 ? wrapObject_->currentData().toInt() : -1;
  const std::optional<Operation> edit =
      logic().wrapAddition(object, wrapMethod_->currentIndex(), wrapFirst_->text(),
                           wrapLast_->text(), &error);
  applyOrShow(edit, error);
}

void MuscleEditorWidget::removeWrap() {
  if (currentMuscle() < 0) return;
  QString error;
  const std::optional<Operation> edit = logic().wrapRemoval(wrapTable_->currentRow(), &error);
  applyOrShow(edit, error);
}

void MuscleEditorWidget::connectChoosers() {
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
}

void MuscleEditorWidget::connectSession() {
  connect(session_, &sdk::ModelSession::modelChanged, this, &MuscleEditorWidget::onModelChanged);
  connect(session_, &sdk::ModelSession::selectionChanged, this,
          &MuscleEditorWidget::onSessionSelection);
  connect(session_, &sdk::ModelSession::modelClosed, this, [this] {
    if (!session_->hasModel()) rebuildLists();
  });
}

MuscleEditorLogic MuscleEditorWidget::logic() const {
  return MuscleEditorLogic(session_->model(), currentMuscle());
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
    const MuscleEditorLogic muscle = logic();
    table_->setRowCount(muscle.pointCount());
    for (int k = 0; k < muscle.pointCount(); ++k) {
      const std::array<QString, 5> row = muscle.pointRow(k);
      for (int column = 0; column < 5; ++column) {
        QTableWidgetItem* item = table_->item(k, column);
        if (!item) {
          item = new QTableWidgetItem;
          table_->setItem(k, column, item);
        }
        item->setText(row[column]);
      }
    }
    for (int i = 0; i < MuscleEditorLogic::kParameterCount; ++i) {
      parameterEdits_[i]->setText(muscle.parameterText(i));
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
  showWraps();
  showPointFields();
}

void MuscleEditorWidget::showPointFields() {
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
  const MuscleEditorLogic muscle = logic();
  updating_ = true;
  for (int a = 0; a < 3; ++a) positionEdits_[a]->setText(muscle.positionText(k, a));
  segmentBox_->setCurrentIndex(muscle.muscle().points[k].segment);
  const int c = rangeCoordinate_->currentIndex();
  if (c >= 0 && c < static_cast<int>(model.coordinates.size())) {
    rangeUnit_->setText(MuscleEditorLogic::coordinateUnit(model.coordinates[c]));
    const std::array<QString, 2> range = muscle.rangeTexts(k, c);
    rangeMin_->setText(range[0]);
    rangeMax_->setText(range[1]);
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
  if (!sdk::applyOrReport(session_, operation, message_)) {
    showMuscle();  // the fields show the model again
    return false;
  }
  return true;
}

// An edit the logic made: applied, or the reason it was refused shown.
bool MuscleEditorWidget::applyOrShow(const std::optional<Operation>& edit, const QString& error) {
  if (!error.isEmpty()) {
    showError(error);
    return false;
  }
  return edit && apply(*edit);
}

void MuscleEditorWidget::showError(const QString& message) {
  message_->setText(message);
  showMuscle();  // the fields show the model again
}

void MuscleEditorWidget::commitTypedPosition() {
  if (updating_) return;
  const int k = currentPoint();
  if (k < 0) return;
  std::array<QString, 3> typed;
  for (int a = 0; a < 3; ++a) typed[a] = positionEdits_[a]->text();
  QString error;
  const std::optional<Operation> edit = logic().positionEdit(k, typed, &error);
  applyOrShow(edit, error);
}

void MuscleEditorWidget::stepSelected(int axis, int direction) {
  if (currentMuscle() < 0) return;
  std::vector<int> points = selectedPoints();
  if (points.empty() && currentPoint() >= 0) points.push_back(currentPoint());
  QString error;
  const std::vector<Operation> moves =
      logic().stepMoves(points, axis, direction, stepSize_->value(), &error);
  if (!error.isEmpty()) {
    showError(error);
    return;
  }
  for (const Operation& move : moves) {
    if (!apply(move)) return;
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
  const int k = currentPoint();
  if (k < 0 || segment < 0) return;
  if (const std::optional<Operation> edit = logic().segmentChange(k, segment)) apply(*edit);
}

void MuscleEditorWidget::addPoint() {
  const int m = currentMuscle();
  if (m < 0) return;
  const std::optional<PointAddition> added =
      logic().pointAddition(currentPoint(), session_->state());
  if (added && apply(added->operation)) session_->setSelection(m, added->index);
}

void MuscleEditorWidget::deletePoint() {
  const int m = currentMuscle();
  if (m < 0) return showError(MuscleEditorLogic::selectPointToDelete());
  QString error;
  const std::optional<Operation> edit = logic().pointDeletion(currentPoint(), &error);
  if (applyOrShow(edit, error)) session_->setSelection(m, -1);
}

void MuscleEditorWidget::attachToBone() {
  if (currentMuscle() < 0) return showError(MuscleEditorLogic::selectPointToAttach());
  QString error;
  const std::optional<Operation> edit =
      logic().boneAttachment(currentPoint(), session_->modelFolder().toStdString(), &error);
  applyOrShow(edit, error);
}

void MuscleEditorWidget::setRange() {
  if (currentMuscle() < 0) return showError(MuscleEditorLogic::selectPointAndCoordinate());
  QString error;
  const std::optional<Operation> edit =
      logic().rangeEdit(currentPoint(), rangeCoordinate_->currentIndex(), rangeMin_->text(),
                        rangeMax_->text(), &error);
  applyOrShow(edit, error);
}

void MuscleEditorWidget::clearRange() {
  if (currentMuscle() < 0) return showError(MuscleEditorLogic::selectPointAndCoordinate());
  QString error;
  const std::optional<Operation> edit =
      logic().rangeClear(currentPoint(), rangeCoordinate_->currentIndex(), &error);
  applyOrShow(edit, error);
}

void MuscleEditorWidget::commitParameter(int i) {
  if (updating_) return;
  if (currentMuscle() < 0) return;
  QString error;
  const std::optional<Operation> edit = logic().parameterEdit(i, parameterEdits_[i]->text(), &error);
  applyOrShow(edit, error);
}

void MuscleEditorWidget::restoreMuscle() {
  if (currentMuscle() < 0) return;
  apply(logic().restore());
}

}  // namespace reconsim::muscle_editor
