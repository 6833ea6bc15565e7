// The joint editor (section 3.3, Figure 3.5): choose a joint, see its order, its
// three rotation axes and its six dofs (tx ty tz r1 r2 r3). A constant is edited
// by typing (degrees for rotations, millimetres for translations), an axis by
// typing its three components (the model keeps it unit length), and a dof that is
// a function of a coordinate shows its spline, whose knots are dragged, added and
// deleted. Every edit is an operation through the session (undoable, logged).
//
// What the fields show and what a typed value becomes is JointEditorLogic's; this
// widget shows it and forwards the operations.
#pragma once

#include <QString>
#include <QWidget>
#include <array>
#include <vector>

#include "JointEditorLogic.h"
#include "reconsim/surgery/Operation.h"

class QButtonGroup;
class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QGridLayout;
class QGroupBox;
class QLayout;

namespace reconsim::sdk {
class ModelSession;
struct ModelChange;
}  // namespace reconsim::sdk

namespace reconsim::joint_editor {

class SplineView;

class JointEditorWidget : public QWidget {
  Q_OBJECT

 public:
  explicit JointEditorWidget(sdk::ModelSession* session, QWidget* parent = nullptr);

  // The joint shown (-1: none) and the dof term whose function the spline shows.
  int currentJoint() const;
  SplineView* splineView() const { return spline_; }
  // Shows the function term `term` of dof `dof` (kTx..kR3) in the spline view;
  // false when that term is not a function.
  Q_INVOKABLE bool showFunction(int dof, int term);
  Q_INVOKABLE bool selectJoint(const QString& name);
  // The name of the function the spline shows (empty: none).
  Q_INVOKABLE QString shownFunction() const;

 private:
  struct TermEditor {
    int dof = 0;
    int term = 0;
    QLineEdit* constant = nullptr;    // a constant term
    QPushButton* function = nullptr;  // a function term
  };

  // The constructor's parts, top to bottom.
  QLayout* buildJointPicker();      // joint menu and Revert joint
  QGroupBox* buildAxisFields();     // the three rotation axes
  QGroupBox* buildDofPanel();       // the six dofs' terms (rows made per joint)
  QLayout* buildSplineBar();        // the knot line and Delete point
  void connectControls();
  void connectSession();

  void onModelChanged(const sdk::ModelChange& change);
  void rebuildJointList();
  void rebuildJoint();  // the rows for the current joint's terms
  bool rowsShowJoint(int joint) const;
  void addTermRow(int dof, const std::vector<DofTerm>& terms);
  void showValues();    // the current joint's numbers into the rows
  void showSpline();
  void updateMarker();
  // The logic of the current joint; only when currentJoint() >= 0.
  JointEditorLogic logic() const;
  DofTermIndex splineTerm() const { return {splineDof_, splineTerm_}; }
  bool apply(const Operation& operation);
  void showError(const QString& message);
  void commitConstant(const TermEditor& editor);
  void commitAxis(int axis);
  void onPointMoved(int index, double x, double y);
  void onPointAdded(double x, double y);
  void deletePoint(int index);
  void revertJoint();

  sdk::ModelSession* session_;
  QComboBox* jointBox_;
  QLabel* info_;
  std::array<std::array<QLineEdit*, 3>, 3> axisEdits_{};
  QWidget* dofPanel_ = nullptr;
  QGridLayout* dofGrid_ = nullptr;
  QButtonGroup* functionButtons_;
  std::vector<TermEditor> terms_;
  SplineView* spline_;
  QLabel* splineInfo_;
  QPushButton* deletePointButton_;
  QPushButton* revertButton_;
  QLabel* message_;
  // The function the spline shows: the dof and term of the current joint.
  int splineDof_ = -1;
  int splineTerm_ = -1;
};

}  // namespace reconsim::joint_editor
