#include "JointEditorWidget.h"

#include <QButtonGroup>
#include <QComboBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>
#include <cmath>
#include <limits>

#include "SplineView.h"
#include "reconsim/model/Units.h"
#include "reconsim/sdk/ModelSession.h"

namespace reconsim::joint_editor {

namespace {
const char* const kAxisComponents[3] = {"x", "y", "z"};

QString shown(double value) {
  return QString::number(value, 'g', 10);
}

// The number typed in `edit`, or nullopt (and the field marked) when it is none.
bool readNumber(QLineEdit* edit, double* value) {
  bool ok = false;
  const double v = edit->text().trimmed().toDouble(&ok);
  if (!ok || !std::isfinite(v)) return false;
  *value = v;
  return true;
}
}  // namespace

JointEditorWidget::JointEditorWidget(sdk::ModelSession* session, QWidget* parent)
    : QWidget(parent), session_(session) {
  setObjectName(QStringLiteral("jointEditor"));
  auto* layout = new QVBoxLayout(this);

  auto* top = new QHBoxLayout;
  top->addWidget(new QLabel(tr("Joint"), this));
  jointBox_ = new QComboBox(this);
  jointBox_->setObjectName(QStringLiteral("jointCombo"));
  top->addWidget(jointBox_, 1);
  revertButton_ = new QPushButton(tr("Revert joint"), this);
  revertButton_->setObjectName(QStringLiteral("revertJoint"));
  revertButton_->setToolTip(tr("Back to the joint and its functions as loaded"));
  top->addWidget(revertButton_);
  layout->addLayout(top);
  info_ = new QLabel(this);
  info_->setObjectName(QStringLiteral("jointInfo"));
  layout->addWidget(info_);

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
  layout->addWidget(axes);

  auto* dofs = new QGroupBox(tr("Degrees of freedom (mm, degrees)"), this);
  auto* dofLayout = new QVBoxLayout(dofs);
  dofLayout->setContentsMargins(2, 2, 2, 2);
  dofPanel_ = new QWidget(dofs);
  dofLayout->addWidget(dofPanel_);
  functionButtons_ = new QButtonGroup(this);
  functionButtons_->setExclusive(true);
  layout->addWidget(dofs);

  spline_ = new SplineView(this);
  layout->addWidget(spline_, 1);
  auto* splineBar = new QHBoxLayout;
  splineInfo_ = new QLabel(this);
  splineInfo_->setObjectName(QStringLiteral("splineInfo"));
  splineBar->addWidget(splineInfo_, 1);
  deletePointButton_ = new QPushButton(tr("Delete point"), this);
  deletePointButton_->setObjectName(QStringLiteral("deleteFunctionPoint"));
  deletePointButton_->setToolTip(tr("Delete the selected knot (or press Delete in the curve)"));
  splineBar->addWidget(deletePointButton_);
  layout->addLayout(splineBar);
  auto* hint = new QLabel(tr("Drag a knot to move it; double-click to add one."), this);
  hint->setEnabled(false);
  layout->addWidget(hint);
  message_ = new QLabel(this);
  message_->setObjectName(QStringLiteral("jointMessage"));
  message_->setWordWrap(true);
  message_->setStyleSheet(QStringLiteral("color: #b00020"));
  layout->addWidget(message_);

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

  connect(session_, &sdk::ModelSession::modelChanged, this, &JointEditorWidget::onModelChanged);
  connect(session_, &sdk::ModelSession::poseChanged, this, &JointEditorWidget::updateMarker);
  connect(session_, &sdk::ModelSession::modelClosed, this, [this] {
    if (!session_->hasModel()) rebuildJointList();
  });
  rebuildJointList();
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
  const DofTerm& t = session_->model().joints[j].dofs[splineDof_].terms[splineTerm_];
  return QString::fromStdString(session_->model().functions[t.function].name);
}

double JointEditorWidget::dofScale(int dof) {
  return Joint::is_rotation(dof) ? radians_to_degrees(1.0) : kMillimetresPerMetre;
}

double JointEditorWidget::coordinateScale(int coordinate) const {
  const Coordinate& c = session_->model().coordinates[coordinate];
  return c.kind == CoordinateKind::Rotational ? radians_to_degrees(1.0) : kMillimetresPerMetre;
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
  // Rows are remade only when the joint's terms are not the ones they show.
  bool same = j >= 0 && !terms_.empty();
  if (same) {
    const Joint& joint = session_->model().joints[j];
    std::size_t count = 0;
    for (int d = 0; d < kDofCount; ++d) count += joint.dofs[d].terms.size();
    same = count == terms_.size();
    for (std::size_t i = 0; same && i < terms_.size(); ++i) {
      const TermEditor& t = terms_[i];
      const auto& terms = joint.dofs[t.dof].terms;
      same = t.term < static_cast<int>(terms.size()) &&
             (terms[t.term].kind == DofTerm::Kind::Constant) == (t.constant != nullptr);
    }
    same = same && dofPanel_->property("joint").toInt() == j;
  }
  if (!same) {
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
      const Model& model = session_->model();
      const Joint& joint = model.joints[j];
      for (int d = 0; d < kDofCount; ++d) {
        dofGrid_->addWidget(new QLabel(QString::fromLatin1(dof_name(d)), dofPanel_), d, 0);
        const auto& terms = joint.dofs[d].terms;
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
            connect(editor.function, &QPushButton::clicked, this,
                    [this, d, t] { showFunction(d, t); });
            dofGrid_->addWidget(editor.function, d, t + 1);
            if (splineDof_ < 0) {
              splineDof_ = d;
              splineTerm_ = t;
            }
          }
          terms_.push_back(editor);
        }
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
  const Model& model = session_->model();
  const Joint& joint = model.joints[j];
  QStringList order;
  for (JointStep s : joint.order) order << QString::fromLatin1(to_string(s));
  info_->setText(tr("%1 \u2192 %2, order %3")
                     .arg(QString::fromStdString(model.segments[joint.parent].name),
                          QString::fromStdString(model.segments[joint.child].name),
                          order.join(QLatin1Char(' '))));
  for (int a = 0; a < 3; ++a) {
    for (int k = 0; k < 3; ++k) {
      QLineEdit* e = axisEdits_[a][k];
      e->setText(shown(joint.axes[a][k]));
    }
  }
  for (const TermEditor& t : terms_) {
    const DofTerm& term = joint.dofs[t.dof].terms[t.term];
    if (t.constant) {
      t.constant->setText(shown(term.constant * dofScale(t.dof)));
    } else {
      t.function->setText(QStringLiteral("%1(%2)").arg(
          QString::fromStdString(model.functions[term.function].name),
          QString::fromStdString(model.coordinates[term.coordinate].name)));
      t.function->setChecked(t.dof == splineDof_ && t.term == splineTerm_);
    }
  }
  showSpline();
}

bool JointEditorWidget::showFunction(int dof, int term) {
  const int j = currentJoint();
  if (j < 0 || dof < 0 || dof >= kDofCount) return false;
  const auto& terms = session_->model().joints[j].dofs[dof].terms;
  if (term < 0 || term >= static_cast<int>(terms.size()) ||
      terms[term].kind != DofTerm::Kind::Function) {
    return false;
  }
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
  const Model& model = session_->model();
  const DofTerm& term = model.joints[j].dofs[splineDof_].terms[splineTerm_];
  const KinematicFunction& f = model.functions[term.function];
  const Coordinate& c = model.coordinates[term.coordinate];
  const double xScale = coordinateScale(term.coordinate);
  const double yScale = dofScale(splineDof_);
  const QString xUnit = c.kind == CoordinateKind::Rotational ? tr("deg") : tr("mm");
  const QString yUnit = Joint::is_rotation(splineDof_) ? tr("deg") : tr("mm");
  spline_->setFunction(
      f.curve, xScale, yScale, QStringLiteral("%1 (%2)").arg(QString::fromStdString(c.name), xUnit),
      QStringLiteral("%1 %2 (%3)")
          .arg(QString::fromStdString(f.name), QString::fromLatin1(dof_name(splineDof_)), yUnit));
  updateMarker();
  const int k = spline_->selectedPoint();
  deletePointButton_->setEnabled(k >= 0);
  if (k >= 0 && k < static_cast<int>(f.curve.size())) {
    splineInfo_->setText(tr("knot %1: %2 %3, %4 %5")
                             .arg(k + 1)
                             .arg(shown(f.curve.x()[k] * xScale), xUnit)
                             .arg(shown(f.curve.y()[k] * yScale), yUnit));
  } else {
    splineInfo_->setText(
        tr("%1: %2 knots").arg(QString::fromStdString(f.name)).arg(f.curve.size()));
  }
}

void JointEditorWidget::updateMarker() {
  const int j = currentJoint();
  if (j < 0 || splineDof_ < 0) {
    spline_->setMarker(std::numeric_limits<double>::quiet_NaN());
    return;
  }
  const DofTerm& term = session_->model().joints[j].dofs[splineDof_].terms[splineTerm_];
  spline_->setMarker(session_->state().q[term.coordinate]);
}

bool JointEditorWidget::apply(const Operation& operation) {
  QString error;
  if (!session_->apply(operation, &error)) {
    showError(error);
    return false;
  }
  message_->clear();
  return true;
}

void JointEditorWidget::showError(const QString& message) {
  message_->setText(message);
  showValues();  // the fields show the model again
}

void JointEditorWidget::commitConstant(const TermEditor& editor) {
  const int j = currentJoint();
  if (j < 0) return;
  const Joint& joint = session_->model().joints[j];
  const DofTerm& term = joint.dofs[editor.dof].terms[editor.term];
  double typed = 0.0;
  if (!readNumber(editor.constant, &typed)) {
    showError(tr("%1: \"%2\" is not a number").arg(dof_name(editor.dof), editor.constant->text()));
    return;
  }
  const double value =
      Joint::is_rotation(editor.dof) ? degrees_to_radians(typed) : typed / kMillimetresPerMetre;
  // editingFinished also comes when the field just loses focus.
  if (shown(term.constant * dofScale(editor.dof)) == editor.constant->text().trimmed()) return;
  apply(SetJointConstant{joint.name, editor.dof, editor.term, value});
}

void JointEditorWidget::commitAxis(int axis) {
  const int j = currentJoint();
  if (j < 0) return;
  const Joint& joint = session_->model().joints[j];
  Eigen::Vector3d direction;
  bool same = true;
  for (int k = 0; k < 3; ++k) {
    if (!readNumber(axisEdits_[axis][k], &direction[k])) {
      showError(tr("axis%1 %2: \"%3\" is not a number")
                    .arg(axis + 1)
                    .arg(kAxisComponents[k], axisEdits_[axis][k]->text()));
      return;
    }
    same = same && shown(joint.axes[axis][k]) == axisEdits_[axis][k]->text().trimmed();
  }
  if (same) return;
  apply(SetJointAxis{joint.name, axis, direction});
}

void JointEditorWidget::onPointMoved(int index, double x, double y) {
  const int j = currentJoint();
  if (j < 0 || splineDof_ < 0) return;
  const DofTerm& term = session_->model().joints[j].dofs[splineDof_].terms[splineTerm_];
  const std::string name = session_->model().functions[term.function].name;
  if (!apply(MoveFunctionPoint{name, index, x, y})) return;
  spline_->selectPoint(index);
}

void JointEditorWidget::onPointAdded(double x, double y) {
  const int j = currentJoint();
  if (j < 0 || splineDof_ < 0) return;
  const DofTerm& term = session_->model().joints[j].dofs[splineDof_].terms[splineTerm_];
  apply(AddFunctionPoint{session_->model().functions[term.function].name, x, y});
}

void JointEditorWidget::deletePoint(int index) {
  const int j = currentJoint();
  if (j < 0 || splineDof_ < 0 || index < 0) return;
  const DofTerm& term = session_->model().joints[j].dofs[splineDof_].terms[splineTerm_];
  if (apply(DeleteFunctionPoint{session_->model().functions[term.function].name, index})) {
    spline_->selectPoint(-1);
  }
}

void JointEditorWidget::revertJoint() {
  const int j = currentJoint();
  if (j < 0) return;
  apply(RestoreJoint{session_->model().joints[j].name});
}

}  // namespace reconsim::joint_editor
