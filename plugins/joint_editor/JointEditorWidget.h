// The joint editor (section 3.3, Figure 3.5): choose a joint, see its order, its
// three rotation axes and its six dofs (tx ty tz r1 r2 r3). A constant is edited
// by typing (degrees for rotations, millimetres for translations), an axis by
// typing its three components (the model keeps it unit length), and a dof that is
// a function of a coordinate shows its spline, whose knots are dragged, added and
// deleted. Every edit is an operation through the session (undoable, logged).
#pragma once

#include <QString>
#include <QWidget>
#include <array>
#include <vector>

#include "reconsim/surgery/Operation.h"

class QButtonGroup;
class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QGridLayout;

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

  void onModelChanged(const sdk::ModelChange& change);
  void rebuildJointList();
  void rebuildJoint();  // the rows for the current joint's terms
  void showValues();    // the current joint's numbers into the rows
  void showSpline();
  void updateMarker();
  bool apply(const Operation& operation);
  void showError(const QString& message);
  void commitConstant(const TermEditor& editor);
  void commitAxis(int axis);
  void onPointMoved(int index, double x, double y);
  void onPointAdded(double x, double y);
  void deletePoint(int index);
  void revertJoint();
  // Display units per SI unit: degrees for rotations, millimetres for translations.
  static double dofScale(int dof);
  double coordinateScale(int coordinate) const;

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
