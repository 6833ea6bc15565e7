#include "JointEditorWidget.h"

#include <QButtonGroup>
#include <QComboBox>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>
#include <limits>
#include <optional>

#include "SplineView.h"
#include "reconsim/sdk/ModelSession.h"
#include "reconsim/sdk/ToolWidgets.h"

namespace reconsim::joint_editor {

namespace {
const char* const kAxisComponents[3] = {"x", "y", "z"};
}  // namespace

JointEditorWidget::JointEditorWidget(sdk::ModelSession* session, QWidget* parent)
    : QWidget(parent), session_(session) {
  setObjectName(QStringLiteral("jointEditor"));
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(buildJointPicker());
  info_ = new QLabel(this);
  info_->setObjectName(QStringLiteral("jointInfo"));
  layout->addWidget(info_);
  layout->addWidget(buildAxisFields());
  layout->addWidget(buildDofPanel());
  spline_ = new SplineView(this);
  layout->addWidget(spline_, 1);
  layout->addLayout(buildSplineBar());
  auto* hint = new QLabel(tr("Drag a knot to move it; double-click to add one."), this);
  hint->setEnabled(false);
  layout->addWidget(hint);
  message_ = sdk::newErrorLabel(QStringLiteral("jointMessage"), this);
  layout->addWidget(message_);

  connectControls();
  connectSession();
  rebuildJointList();
}

QLayout* JointEditorWidget::buildJointPicker() {
  auto* top = new QHBoxLayout;
  top->addWidget(new QLabel(tr("Joint"), this));
  jointBox_ = new QComboBox(this);
  jointBox_->setObjectName(QStringLiteral("jointCombo"));
  top->addWidget(jointBox_, 1);
  revertButton_ = new QPushButton(tr("Revert joint"), this);
  revertButton_->setObjectName(QStringLiteral("revertJoint"));
  revertButton_->setToolTip(tr("Back to the joint and its functions as loaded"));
  top->addWidget(revertButton_);
  return top;
}

QGroupBox* JointEditorWidget::buildAxisFields() {
  auto* axes = new QGroupBox(tr("Rotation axes (unit length)"), this);
  auto* axisGrid = new QGridLayout(axes);
  for (int a = 0; a < 3; ++a) {
    axisGrid->addWidget(new QLabel(QStringLiteral("axis%1").arg(a + 1), axes), a, 0);
    for (int k = 0; k < 3; ++k) {
      auto* edit = new QLineEdit(axes);
      edit->setObjectName(QStringLiteral("axis%1.%2").arg(a + 1).arg(kAxisComponents[k]));
      edit->setMinimumWidth(60);
      axisGrid->addWidget(edit, a, k + 1);
      axisEdits_[a][k] = edit;
      connect(edit, &QLineEdit::editingFinished, this, [this, a] { commitAxis(a); });
    }
  }
  return axes;
}

QGroupBox* JointEditorWidget::buildDofPanel() {
  auto* dofs = new QGroupBox(tr("Degrees of freedom (mm, degrees)"), this);
  auto* dofLayout = new QVBoxLayout(dofs);
  dofLayout->setContentsMargins(2, 2, 2, 2);
  // A placeholder: rebuildJoint() replaces it with the rows of the chosen joint.
  dofPanel_ = new QWidget(dofs);
  dofLayout->addWidget(dofPanel_);
  functionButtons_ = new QButtonGroup(this);
  functionButtons_->setExclusive(true);
  return dofs;
}

QLayout* JointEditorWidget::buildSplineBar() {
  auto* splineBar = new QHBoxLayout;
  splineInfo_ = new QLabel(this);
  splineInfo_->setObjectName(QStringLiteral("splineInfo"));
  splineBar->addWidget(splineInfo_, 1);
  deletePointButton_ = new QPushButton(tr("Delete point"), this);
  deletePointButton_->setObjectName(QStringLiteral("deleteFunctionPoint"));
  deletePointButton_->setToolTip(tr("Delete the selected knot (or press Delete in the curve)"));
  splineBar->addWidget(deletePointButton_);
  return splineBar;
}

void JointEditorWidget::connectControls() {
  connect(jointBox_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] {
    splineDof_ = splineTerm_ = -1;
    message_->clear();
    rebuildJoint();
  });
  connect(revertButton_, &QPushButton::clicked, this, &JointEditorWidget::revertJoint);
  connect(spline_, &SplineView::pointMoved, this, &JointEditorWidget::onPointMoved);
  connect(spline_, &SplineView::pointAdded, this, &JointEditorWidget::onPointAdded);
  connect(spline_, &SplineView::pointDeleteRequested, this, &JointEditorWidget::deletePoint);
  connect(spline_, &SplineView::selectedPointChanged, this, [this] { showSpline(); });
  connect(deletePointButton_, &QPushButton::clicked, this,
          [this] { deletePoint(spline_->selectedPoint()); });
}

void JointEditorWidget::connectSession() {
  connect(session_, &sdk::ModelSession::modelChanged, this, &JointEditorWidget::onModelChanged);
  connect(session_, &sdk::ModelSession::poseChanged, this, &JointEditorWidget::updateMarker);
  connect(session_, &sdk::ModelSession::modelClosed, this, [this] {
    if (!session_->hasModel()) rebuildJointList();
  });
}

int JointEditorWidget::currentJoint() const {
  if (!session_->hasModel()) return -1;
  const int j = jointBox_->currentIndex();
  return j >= 0 && j < static_cast<int>(session_->model().joints.size()) ? j : -1;
}

bool JointEditorWidget::selectJoint(const QString& name) {
  const int i = jointBox_->findText(name);
  if (i < 0) return false;
  jointBox_->setCurrentIndex(i);
  return true;
}

QString JointEditorWidget::shownFunction() const {
  const int j = currentJoint();
  if (j < 0 || splineDof_ < 0) return {};
  return QString::fromStdString(logic().function(splineTerm()).name);
}

JointEditorLogic JointEditorWidget::logic() const {
  return JointEditorLogic(session_->model(), currentJoint());
}

void JointEditorWidget::onModelChanged(const sdk::ModelChange& change) {
  using Kind = sdk::ModelChange::Kind;
  switch (change.kind) {
    case Kind::Everything:
      rebuildJointList();
      return;
    case Kind::Muscle:
    case Kind::MuscleList:
      return;  // nothing of a joint
    default:
      // A joint, a function, a coordinate (its value moves the marker) or all the
      // kinematics: the numbers are shown again; rows are rebuilt only if the
      // joint's terms changed (a revert), so a field being edited stays.
      rebuildJoint();
      return;
  }
}

void JointEditorWidget::rebuildJointList() {
  const QString previous = jointBox_->currentText();
  {
    QSignalBlocker block(jointBox_);
    jointBox_->clear();
    if (session_->hasModel()) {
      for (const Joint& j : session_->model().joints) {
        jointBox_->addItem(QString::fromStdString(j.name));
      }
      const int keep = jointBox_->findText(previous);
      jointBox_->setCurrentIndex(keep >= 0 ? keep : 0);
    }
  }
  splineDof_ = splineTerm_ = -1;
  rebuildJoint();
}

void JointEditorWidget::rebuildJoint() {
  const int j = currentJoint();
  if (!rowsShowJoint(j)) {
    // The old rows may be the sender of the signal that got us here: they go later.
    for (QAbstractButton* b : functionButtons_->buttons()) functionButtons_->removeButton(b);
    QWidget* old = dofPanel_;
    dofPanel_ = new QWidget(old->parentWidget());
    old->parentWidget()->layout()->replaceWidget(old, dofPanel_);
    old->hide();
    old->deleteLater();
    terms_.clear();
    dofPanel_->setProperty("joint", j);
    dofGrid_ = new QGridLayout(dofPanel_);
    dofGrid_->setContentsMargins(0, 0, 0, 0);
    if (j >= 0) {
      const Joint& joint = session_->model().joints[j];
      for (int d = 0; d < kDofCount; ++d) addTermRow(d, joint.dofs[d].terms);
      if (splineDof_ < 0) {
        const DofTermIndex first = logic().firstFunction();
        splineDof_ = first.dof;
        splineTerm_ = first.term;
      }
    } else {
      splineDof_ = splineTerm_ = -1;
    }
  }
  for (const auto& row : axisEdits_) {
    for (QLineEdit* e : row) e->setEnabled(j >= 0);
  }
  revertButton_->setEnabled(j >= 0);
  showValues();
}

// Rows are remade only when the joint's terms are not the ones they show, so that a
// field being edited stays.
bool JointEditorWidget::rowsShowJoint(int j) const {
  if (j < 0 || terms_.empty()) return false;
  const Joint& joint = session_->model().joints[j];
  std::size_t count = 0;
  for (int d = 0; d < kDofCount; ++d) count += joint.dofs[d].terms.size();
  if (count != terms_.size()) return false;
  for (const TermEditor& t : terms_) {
    const auto& terms = joint.dofs[t.dof].terms;
    if (t.term >= static_cast<int>(terms.size()) ||
        (terms[t.term].kind == DofTerm::Kind::Constant) != (t.constant != nullptr)) {
      return false;
    }
  }
  return dofPanel_->property("joint").toInt() == j;
}

// One dof's row: its name, then a field for each constant term and a button for
// each function term (which shows that function's spline).
void JointEditorWidget::addTermRow(int d, const std::vector<DofTerm>& terms) {
  dofGrid_->addWidget(new QLabel(QString::fromLatin1(dof_name(d)), dofPanel_), d, 0);
  if (terms.empty()) {
    dofGrid_->addWidget(new QLabel(tr("(none)"), dofPanel_), d, 1);
  }
  for (int t = 0; t < static_cast<int>(terms.size()); ++t) {
    TermEditor editor;
    editor.dof = d;
    editor.term = t;
    const QString id = QStringLiteral("%1.%2").arg(QString::fromLatin1(dof_name(d))).arg(t);
    if (terms[t].kind == DofTerm::Kind::Constant) {
      editor.constant = new QLineEdit(dofPanel_);
      editor.constant->setObjectName(QStringLiteral("constant.") + id);
      editor.constant->setToolTip(Joint::is_rotation(d) ? tr("degrees") : tr("millimetres"));
      connect(editor.constant, &QLineEdit::editingFinished, this,
              [this, editor] { commitConstant(editor); });
      dofGrid_->addWidget(editor.constant, d, t + 1);
    } else {
      editor.function = new QPushButton(dofPanel_);
      editor.function->setObjectName(QStringLiteral("function.") + id);
      editor.function->setCheckable(true);
      editor.function->setToolTip(tr("Show this function's curve"));
      functionButtons_->addButton(editor.function);
      connect(editor.function, &QPushButton::clicked, this, [this, d, t] { showFunction(d, t); });
      dofGrid_->addWidget(editor.function, d, t + 1);
    }
    terms_.push_back(editor);
  }
}

void JointEditorWidget::showValues() {
  const int j = currentJoint();
  if (j < 0) {
    info_->clear();
    for (const auto& row : axisEdits_) {
      for (QLineEdit* e : row) e->clear();
    }
    showSpline();
    return;
  }
  const JointEditorLogic joint = logic();
  info_->setText(joint.summary());
  for (int a = 0; a < 3; ++a) {
    for (int k = 0; k < 3; ++k) axisEdits_[a][k]->setText(joint.axisText(a, k));
  }
  for (const TermEditor& t : terms_) {
    const DofTermIndex term{t.dof, t.term};
    if (t.constant) {
      t.constant->setText(joint.constantText(term));
    } else {
      t.function->setText(joint.functionLabel(term));
      t.function->setChecked(term == splineTerm());
    }
  }
  showSpline();
}

bool JointEditorWidget::showFunction(int dof, int term) {
  const int j = currentJoint();
  if (j < 0 || !logic().isFunction({dof, term})) return false;
  if (dof != splineDof_ || term != splineTerm_) {
    splineDof_ = dof;
    splineTerm_ = term;
    spline_->clearFunction();  // another function: no knot stays selected
  }
  showValues();
  return true;
}

void JointEditorWidget::showSpline() {
  const int j = currentJoint();
  if (j < 0 || splineDof_ < 0) {
    spline_->clearFunction();
    splineInfo_->clear();
    deletePointButton_->setEnabled(false);
    return;
  }
  const JointEditorLogic joint = logic();
  const SplineAxes axes = joint.splineAxes(splineTerm());
  spline_->setFunction(joint.function(splineTerm()).curve, axes.x_scale, axes.y_scale,
                       axes.x_title, axes.y_title);
  updateMarker();
  const int k = spline_->selectedPoint();
  deletePointButton_->setEnabled(k >= 0);
  splineInfo_->setText(joint.splineInfo(splineTerm(), k));
}

void JointEditorWidget::updateMarker() {
  const int j = currentJoint();
  if (j < 0 || splineDof_ < 0) {
    spline_->setMarker(std::numeric_limits<double>::quiet_NaN());
    return;
  }
  spline_->setMarker(logic().markerValue(splineTerm(), session_->state().q));
}

bool JointEditorWidget::apply(const Operation& operation) {
  if (!sdk::applyOrReport(session_, operation, message_)) {
    showValues();  // the fields show the model again
    return false;
  }
  return true;
}

void JointEditorWidget::showError(const QString& message) {
  message_->setText(message);
  showValues();  // the fields show the model again
}

void JointEditorWidget::commitConstant(const TermEditor& editor) {
  if (currentJoint() < 0) return;
  QString error;
  const std::optional<Operation> edit =
      logic().constantEdit({editor.dof, editor.term}, editor.constant->text(), &error);
  if (!error.isEmpty()) {
    showError(error);
  } else if (edit) {
    apply(*edit);
  }
}

void JointEditorWidget::commitAxis(int axis) {
  if (currentJoint() < 0) return;
  std::array<QString, 3> typed;
  for (int k = 0; k < 3; ++k) typed[k] = axisEdits_[axis][k]->text();
  QString error;
  const std::optional<Operation> edit = logic().axisEdit(axis, typed, &error);
  if (!error.isEmpty()) {
    showError(error);
  } else if (edit) {
    apply(*edit);
  }
}

void JointEditorWidget::onPointMoved(int index, double x, double y) {
  if (currentJoint() < 0 || splineDof_ < 0) return;
  if (!apply(logic().moveKnot(splineTerm(), index, x, y))) return;
  spline_->selectPoint(index);
}

void JointEditorWidget::onPointAdded(double x, double y) {
  if (currentJoint() < 0 || splineDof_ < 0) return;
  apply(logic().addKnot(splineTerm(), x, y));
}

void JointEditorWidget::deletePoint(int index) {
  if (currentJoint() < 0 || splineDof_ < 0 || index < 0) return;
  if (apply(logic().deleteKnot(splineTerm(), index))) spline_->selectPoint(-1);
}

void JointEditorWidget::revertJoint() {
  if (currentJoint() < 0) return;
  apply(logic().revert());
}

}  // namespace reconsim::joint_editor
