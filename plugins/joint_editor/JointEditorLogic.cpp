#include "JointEditorLogic.h"

#include <QStringList>
#include <cmath>

#include "reconsim/model/Units.h"

namespace reconsim::joint_editor {

namespace {
const char* const kAxisComponents[3] = {"x", "y", "z"};

// The number typed, or false when the text is none (or not finite).
bool readNumber(const QString& text, double* value) {
  bool ok = false;
  const double v = text.trimmed().toDouble(&ok);
  if (!ok || !std::isfinite(v)) return false;
  *value = v;
  return true;
}
}  // namespace

JointEditorLogic::JointEditorLogic(const Model& model, int joint) : model_(model), joint_(joint) {}

double JointEditorLogic::dofScale(int dof) {
  return Joint::is_rotation(dof) ? radians_to_degrees(1.0) : kMillimetresPerMetre;
}

double JointEditorLogic::coordinateScale(const Coordinate& coordinate) {
  return coordinate.kind == CoordinateKind::Rotational ? radians_to_degrees(1.0)
                                                       : kMillimetresPerMetre;
}

QString JointEditorLogic::shown(double value) {
  return QString::number(value, 'g', 10);
}

QString JointEditorLogic::summary() const {
  const Joint& j = joint();
  QStringList order;
  for (JointStep s : j.order) order << QString::fromLatin1(to_string(s));
  return tr("%1 \u2192 %2, order %3")
      .arg(QString::fromStdString(model_.segments[j.parent].name),
           QString::fromStdString(model_.segments[j.child].name), order.join(QLatin1Char(' ')));
}

QString JointEditorLogic::axisText(int axis, int component) const {
  return shown(joint().axes[axis][component]);
}

QString JointEditorLogic::constantText(DofTermIndex term) const {
  return shown(joint().dofs[term.dof].terms[term.term].constant * dofScale(term.dof));
}

QString JointEditorLogic::functionLabel(DofTermIndex term) const {
  const DofTerm& t = joint().dofs[term.dof].terms[term.term];
  return QStringLiteral("%1(%2)").arg(QString::fromStdString(model_.functions[t.function].name),
                                      QString::fromStdString(model_.coordinates[t.coordinate].name));
}

bool JointEditorLogic::isFunction(DofTermIndex term) const {
  if (term.dof < 0 || term.dof >= kDofCount) return false;
  const auto& terms = joint().dofs[term.dof].terms;
  return term.term >= 0 && term.term < static_cast<int>(terms.size()) &&
         terms[term.term].kind == DofTerm::Kind::Function;
}

DofTermIndex JointEditorLogic::firstFunction() const {
  for (int d = 0; d < kDofCount; ++d) {
    const auto& terms = joint().dofs[d].terms;
    for (int t = 0; t < static_cast<int>(terms.size()); ++t) {
      if (terms[t].kind == DofTerm::Kind::Function) return {d, t};
    }
  }
  return {};
}

const KinematicFunction& JointEditorLogic::function(DofTermIndex term) const {
  return model_.functions[joint().dofs[term.dof].terms[term.term].function];
}

SplineAxes JointEditorLogic::splineAxes(DofTermIndex term) const {
  const DofTerm& t = joint().dofs[term.dof].terms[term.term];
  const Coordinate& c = model_.coordinates[t.coordinate];
  SplineAxes axes;
  axes.x_scale = coordinateScale(c);
  axes.y_scale = dofScale(term.dof);
  axes.x_unit = c.kind == CoordinateKind::Rotational ? tr("deg") : tr("mm");
  axes.y_unit = Joint::is_rotation(term.dof) ? tr("deg") : tr("mm");
  axes.x_title = QStringLiteral("%1 (%2)").arg(QString::fromStdString(c.name), axes.x_unit);
  axes.y_title = QStringLiteral("%1 %2 (%3)")
                     .arg(QString::fromStdString(function(term).name),
                          QString::fromLatin1(dof_name(term.dof)), axes.y_unit);
  return axes;
}

QString JointEditorLogic::splineInfo(DofTermIndex term, int knot) const {
  const KinematicFunction& f = function(term);
  if (knot >= 0 && knot < static_cast<int>(f.curve.size())) {
    const SplineAxes axes = splineAxes(term);
    return tr("knot %1: %2 %3, %4 %5")
        .arg(knot + 1)
        .arg(shown(f.curve.x()[knot] * axes.x_scale), axes.x_unit)
        .arg(shown(f.curve.y()[knot] * axes.y_scale), axes.y_unit);
  }
  return tr("%1: %2 knots").arg(QString::fromStdString(f.name)).arg(f.curve.size());
}

double JointEditorLogic::markerValue(DofTermIndex term, const std::vector<double>& q) const {
  return q[joint().dofs[term.dof].terms[term.term].coordinate];
}

std::optional<Operation> JointEditorLogic::constantEdit(DofTermIndex term, const QString& typed,
                                                        QString* error) const {
  error->clear();
  double value = 0.0;
  if (!readNumber(typed, &value)) {
    *error = tr("%1: \"%2\" is not a number").arg(dof_name(term.dof), typed);
    return std::nullopt;
  }
  // The field's editingFinished also comes when it merely loses focus.
  if (constantText(term) == typed.trimmed()) return std::nullopt;
  const double si =
      Joint::is_rotation(term.dof) ? degrees_to_radians(value) : value / kMillimetresPerMetre;
  return Operation(SetJointConstant{joint().name, term.dof, term.term, si});
}

std::optional<Operation> JointEditorLogic::axisEdit(int axis, const std::array<QString, 3>& typed,
                                                    QString* error) const {
  error->clear();
  Eigen::Vector3d direction;
  bool same = true;
  for (int k = 0; k < 3; ++k) {
    if (!readNumber(typed[k], &direction[k])) {
      *error = tr("axis%1 %2: \"%3\" is not a number")
                   .arg(axis + 1)
                   .arg(kAxisComponents[k], typed[k]);
      return std::nullopt;
    }
    same = same && axisText(axis, k) == typed[k].trimmed();
  }
  if (same) return std::nullopt;
  return Operation(SetJointAxis{joint().name, axis, direction});
}

Operation JointEditorLogic::moveKnot(DofTermIndex term, int knot, double x, double y) const {
  return MoveFunctionPoint{function(term).name, knot, x, y};
}

Operation JointEditorLogic::addKnot(DofTermIndex term, double x, double y) const {
  return AddFunctionPoint{function(term).name, x, y};
}

Operation JointEditorLogic::deleteKnot(DofTermIndex term, int knot) const {
  return DeleteFunctionPoint{function(term).name, knot};
}

Operation JointEditorLogic::revert() const {
  return RestoreJoint{joint().name};
}

}  // namespace reconsim::joint_editor
