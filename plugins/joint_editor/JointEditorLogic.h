// The joint editor's logic, without widgets (Slicer's module logic): for one joint of
// a model, the texts the editor shows in display units, and the operations a typed
// value or a knot edit becomes, or the reason a typed value is refused. The widget
// shows these and forwards the operations to the session; this class holds no
// widgets, so it is tested without a window.
//
// Display units: degrees for rotations, millimetres for translations; the model and
// the operations are SI (radians, metres).
#pragma once

#include <QCoreApplication>
#include <QString>
#include <array>
#include <optional>

#include "reconsim/model/Model.h"
#include "reconsim/surgery/Operation.h"

namespace reconsim::joint_editor {

// One term of a joint's dof (kTx..kR3, then the term's index); dof -1: none.
struct DofTermIndex {
  int dof = -1;
  int term = -1;
  bool valid() const { return dof >= 0 && term >= 0; }
  bool operator==(const DofTermIndex& other) const {
    return dof == other.dof && term == other.term;
  }
};

// The spline view's scales and axis titles for a function term.
struct SplineAxes {
  double x_scale = 1.0;  // display units per SI unit of the coordinate
  double y_scale = 1.0;  // ... of the dof
  QString x_unit;        // "deg" or "mm"
  QString y_unit;
  QString x_title;       // "knee_angle (deg)"
  QString y_title;       // "f1 tx (mm)"
};

class JointEditorLogic {
  Q_DECLARE_TR_FUNCTIONS(JointEditorLogic)

 public:
  // `joint` indexes model.joints and must be valid; the model must outlive this.
  JointEditorLogic(const Model& model, int joint);

  // Display units per SI unit: degrees for rotations, millimetres for translations.
  static double dofScale(int dof);
  static double coordinateScale(const Coordinate& coordinate);
  // How the editor writes a number (ten significant digits). A field still holding
  // this text was not changed by the user, even where the text is rounded.
  static QString shown(double value);

  const Joint& joint() const { return model_.joints[joint_]; }
  // "parent -> child, order t r1 r2 r3".
  QString summary() const;
  // The field texts: an axis component, a constant (display units), and a function
  // term's button ("f1(knee_angle)").
  QString axisText(int axis, int component) const;
  QString constantText(DofTermIndex term) const;
  QString functionLabel(DofTermIndex term) const;

  // Whether `term` exists and is a function of a coordinate.
  bool isFunction(DofTermIndex term) const;
  // The first function term, dofs in order (tx..r3); invalid when there is none.
  DofTermIndex firstFunction() const;
  // The function a term uses; the term must be a function term.
  const KinematicFunction& function(DofTermIndex term) const;
  SplineAxes splineAxes(DofTermIndex term) const;
  // The line under the spline: the selected knot's values (index -1: the knot count).
  QString splineInfo(DofTermIndex term, int knot) const;
  // The coordinate value (SI) the spline's marker shows in `state`.
  double markerValue(DofTermIndex term, const std::vector<double>& q) const;

  // A typed constant (display units) as a SetJointConstant. Nothing, with `error`
  // empty, when the text is the value as shown (focus left the field); nothing, with
  // `error` set, when it is not a number.
  std::optional<Operation> constantEdit(DofTermIndex term, const QString& typed,
                                        QString* error) const;
  // A typed rotation axis (three components) as a SetJointAxis; the same rules.
  std::optional<Operation> axisEdit(int axis, const std::array<QString, 3>& typed,
                                    QString* error) const;
  // Knot edits of a function term's spline (SI values, as the spline view gives them).
  Operation moveKnot(DofTermIndex term, int knot, double x, double y) const;
  Operation addKnot(DofTermIndex term, double x, double y) const;
  Operation deleteKnot(DofTermIndex term, int knot) const;
  // Back to the joint and its functions as loaded.
  Operation revert() const;

 private:
  const Model& model_;
  int joint_;
};

}  // namespace reconsim::joint_editor
