#include "MuscleEditorLogic.h"

#include <QStringList>
#include <algorithm>
#include <cmath>
#include <exception>

#include "reconsim/io/SegmentSurface.h"
#include "reconsim/model/MusclePath.h"
#include "reconsim/model/Units.h"
#include "reconsim/surgery/AttachToBone.h"

namespace reconsim::muscle_editor {

namespace {
const char* const kAxisNames[3] = {"x", "y", "z"};

const std::array<ParameterField, MuscleEditorLogic::kParameterCount> kParameters = {{
    {MuscleParameter::MaxForce, "max_force", "Peak force (N)", 1.0, "N"},
    {MuscleParameter::OptimalFiberLength, "optimal_fiber_length", "Optimal fiber length (mm)",
     kMillimetresPerMetre, "m"},
    {MuscleParameter::TendonSlackLength, "tendon_slack_length", "Tendon slack length (mm)",
     kMillimetresPerMetre, "m"},
    {MuscleParameter::PennationAngle, "pennation_angle", "Pennation angle (deg)",
     radians_to_degrees(1.0), "deg"},
    {MuscleParameter::Activation, "activation", "Activation (0 to 1)", 1.0, "no unit, 0 to 1"},
}};

// The number typed, or false when the text is none (or not finite).
bool readNumber(const QString& text, double* value) {
  bool ok = false;
  const double v = text.trimmed().toDouble(&ok);
  if (!ok || !std::isfinite(v)) return false;
  *value = v;
  return true;
}
}  // namespace

const std::array<ParameterField, MuscleEditorLogic::kParameterCount>&
MuscleEditorLogic::parameterFields() {
  return kParameters;
}

QString MuscleEditorLogic::parameterLabel(int parameter) {
  return tr(kParameters[parameter].label);
}

QString MuscleEditorLogic::parameterToolTip(int parameter) {
  const ParameterField& field = kParameters[parameter];
  return field.scale == 1.0 || field.parameter == MuscleParameter::PennationAngle
             ? tr("Lua: muscle.%1 (%2)").arg(field.name, field.unit)
             : tr("Lua: muscle.%1 (%2; shown here in mm)").arg(field.name, field.unit);
}

double MuscleEditorLogic::coordinateScale(const Coordinate& coordinate) {
  return coordinate.kind == CoordinateKind::Rotational ? radians_to_degrees(1.0)
                                                       : kMillimetresPerMetre;
}

QString MuscleEditorLogic::coordinateUnit(const Coordinate& coordinate) {
  return coordinate.kind == CoordinateKind::Rotational ? tr("deg") : tr("mm");
}

QString MuscleEditorLogic::shown(double value) {
  return QString::number(value, 'g', 10);
}

QString MuscleEditorLogic::selectPointToDelete() {
  return tr("Select a point to delete");
}

QString MuscleEditorLogic::selectPointToAttach() {
  return tr("Select a point to attach");
}

QString MuscleEditorLogic::selectPointAndCoordinate() {
  return tr("Select a point and a coordinate");
}

MuscleEditorLogic::MuscleEditorLogic(const Model& model, int muscle)
    : model_(model), muscle_(muscle) {}

std::array<QString, 5> MuscleEditorLogic::pointRow(int point) const {
  const PathPoint& p = muscle().points[point];
  std::array<QString, 5> row;
  row[0] = QString::fromStdString(model_.segments[p.segment].name);
  for (int a = 0; a < 3; ++a) {
    row[1 + a] = QString::number(p.position[a] * kMillimetresPerMetre, 'f', 2);
  }
  QStringList ranges;
  for (const CoordinateRange& r : p.ranges) {
    const Coordinate& c = model_.coordinates[r.coordinate];
    const double s = coordinateScale(c);
    ranges << QStringLiteral("%1 %2..%3")
                  .arg(QString::fromStdString(c.name), shown(r.min * s), shown(r.max * s));
  }
  row[4] = ranges.join(QStringLiteral("; "));
  return row;
}

QString MuscleEditorLogic::positionText(int point, int axis) const {
  return shown(muscle().points[point].position[axis] * kMillimetresPerMetre);
}

QString MuscleEditorLogic::parameterText(int parameter) const {
  return shown(model_.parameter(muscle_, kParameters[parameter].parameter) *
               kParameters[parameter].scale);
}

std::array<QString, 2> MuscleEditorLogic::rangeTexts(int point, int coordinate) const {
  std::array<QString, 2> texts;
  const double s = coordinateScale(model_.coordinates[coordinate]);
  for (const CoordinateRange& r : muscle().points[point].ranges) {
    if (r.coordinate != coordinate) continue;
    texts = {shown(r.min * s), shown(r.max * s)};
  }
  return texts;
}

std::optional<Operation> MuscleEditorLogic::positionEdit(int point,
                                                         const std::array<QString, 3>& typed,
                                                         QString* error) const {
  error->clear();
  const PathPoint& p = muscle().points[point];
  Eigen::Vector3d position;
  for (int a = 0; a < 3; ++a) {
    double value = 0.0;
    if (!readNumber(typed[a], &value)) {
      *error = tr("%1: \"%2\" is not a number").arg(kAxisNames[a], typed[a]);
      return std::nullopt;
    }
    // A field left as shown keeps the exact value (the text may be rounded).
    position[a] =
        typed[a].trimmed() == positionText(point, a) ? p.position[a] : value / kMillimetresPerMetre;
  }
  if (position == p.position) return std::nullopt;  // editingFinished on a mere loss of focus
  return Operation(MovePathPoint{muscle().name, point, position});
}

std::vector<Operation> MuscleEditorLogic::stepMoves(const std::vector<int>& points, int axis,
                                                    int direction, double stepMillimetres,
                                                    QString* error) const {
  error->clear();
  if (points.empty()) {
    *error = tr("Select a point to move");
    return {};
  }
  const double step = direction * stepMillimetres / kMillimetresPerMetre;
  std::vector<Operation> moves;
  for (int k : points) {
    // Each move changes only its own point, so all are computed from this model.
    Eigen::Vector3d position = muscle().points[k].position;
    position[axis] += step;
    moves.push_back(MovePathPoint{muscle().name, k, position});
  }
  return moves;
}

std::optional<Operation> MuscleEditorLogic::segmentChange(int point, int segment) const {
  if (muscle().points[point].segment == segment) return std::nullopt;
  return Operation(SetPointSegment{muscle().name, point, model_.segments[segment].name});
}

std::optional<PointAddition> MuscleEditorLogic::pointAddition(int current,
                                                              const State& state) const {
  const int n = pointCount();
  int a = std::max(0, current);
  int b = a + 1;
  if (b >= n) {
    b = a;
    a = a - 1;
  }
  if (a < 0) return std::nullopt;
  const auto& points = muscle().points;
  const Eigen::Vector3d middle =
      0.5 * (point_in_root(model_, points[a], state) + point_in_root(model_, points[b], state));
  const int segment = points[current >= 0 ? current : a].segment;
  const Eigen::Vector3d local = state.segment_to_root[segment].inverse().apply(middle);
  return PointAddition{AddPathPoint{muscle().name, b, model_.segments[segment].name, local}, b};
}

std::optional<Operation> MuscleEditorLogic::pointDeletion(int point, QString* error) const {
  error->clear();
  if (point < 0) {
    *error = selectPointToDelete();
    return std::nullopt;
  }
  return Operation(DeletePathPoint{muscle().name, point});
}

std::optional<Operation> MuscleEditorLogic::boneAttachment(int point,
                                                           const std::string& modelFolder,
                                                           QString* error) const {
  error->clear();
  if (point < 0) {
    *error = selectPointToAttach();
    return std::nullopt;
  }
  const PathPoint& p = muscle().points[point];
  try {
    // Read when asked (a few bones, milliseconds): the files may have changed.
    const std::vector<BoneMesh> bones =
        read_segment_bones(model_, p.segment, bone_folders(modelFolder, model_.bone_path));
    return Operation(attach_point_to_bone(model_, bones, muscle().name, point));
  } catch (const std::exception& failure) {
    *error = tr("Cannot attach to the bone of %1: %2")
                 .arg(QString::fromStdString(model_.segments[p.segment].name),
                      QString::fromUtf8(failure.what()));
    return std::nullopt;
  }
}

std::optional<Operation> MuscleEditorLogic::rangeEdit(int point, int coordinate,
                                                      const QString& min, const QString& max,
                                                      QString* error) const {
  error->clear();
  if (point < 0 || coordinate < 0) {
    *error = selectPointAndCoordinate();
    return std::nullopt;
  }
  const Coordinate& c = model_.coordinates[coordinate];
  double low = 0.0, high = 0.0;
  if (!readNumber(min, &low) || !readNumber(max, &high)) {
    *error = tr("The range needs two numbers (min and max)");
    return std::nullopt;
  }
  const double s = coordinateScale(c);
  return Operation(SetPointRange{muscle().name, point, c.name, low / s, high / s});
}

std::optional<Operation> MuscleEditorLogic::rangeClear(int point, int coordinate,
                                                       QString* error) const {
  error->clear();
  if (point < 0 || coordinate < 0) {
    *error = selectPointAndCoordinate();
    return std::nullopt;
  }
  return Operation(ClearPointRange{muscle().name, point, model_.coordinates[coordinate].name});
}

std::optional<Operation> MuscleEditorLogic::parameterEdit(int parameter, const QString& typed,
                                                          QString* error) const {
  error->clear();
  const ParameterField& field = kParameters[parameter];
  if (typed.trimmed() == parameterText(parameter)) return std::nullopt;
  double value = 0.0;
  if (!readNumber(typed, &value)) {
    *error = tr("%1: \"%2\" is not a number").arg(parameterLabel(parameter), typed);
    return std::nullopt;
  }
  return Operation(SetMuscleParameter{muscle().name, field.parameter, value / field.scale});
}

Operation MuscleEditorLogic::restore() const {
  return RestoreMuscle{muscle().name};
}

std::array<QString, 4> MuscleEditorLogic::wrapRow(int wrap) const {
  const MuscleWrap& w = muscle().wraps.at(wrap);
  const bool known = w.object >= 0 && w.object < static_cast<int>(model_.wrap_objects.size());
  const QString name = known ? QString::fromStdString(model_.wrap_objects[w.object].name) : tr("?");
  const QString shape = known ? QString::fromUtf8(to_string(model_.wrap_objects[w.object].shape))
                              : QString();
  QString range;
  if (w.first < 1 && w.last < 1) {
    range = tr("all");
  } else {
    range = (w.first < 1 ? tr("start") : QString::number(w.first)) + QStringLiteral("..") +
            (w.last < 1 ? tr("end") : QString::number(w.last));
  }
  return {name, shape, QString::fromUtf8(to_string(w.method)), range};
}

std::vector<int> MuscleEditorLogic::wrapObjectsToAdd() const {
  std::vector<int> objects;
  for (int o = 0; o < static_cast<int>(model_.wrap_objects.size()); ++o) {
    const bool listed = std::any_of(muscle().wraps.begin(), muscle().wraps.end(),
                                    [&](const MuscleWrap& w) { return w.object == o; });
    if (!listed) objects.push_back(o);
  }
  return objects;
}

std::optional<Operation> MuscleEditorLogic::wrapAddition(int object, int method,
                                                         const QString& first,
                                                         const QString& last,
                                                         QString* error) const {
  if (object < 0 || object >= static_cast<int>(model_.wrap_objects.size())) {
    *error = tr("Choose a wrap object to add");
    return std::nullopt;
  }
  // An empty bound is the path's end; otherwise a whole point number.
  auto bound = [&](const QString& text, int* value) {
    if (text.trimmed().isEmpty()) {
      *value = -1;
      return true;
    }
    bool ok = false;
    *value = text.trimmed().toInt(&ok);
    return ok;
  };
  AddMuscleWrap op;
  op.muscle = muscle().name;
  op.object = model_.wrap_objects[object].name;
  const WrapMethod methods[] = {WrapMethod::Hybrid, WrapMethod::Midpoint, WrapMethod::Axial};
  op.method = methods[std::clamp(method, 0, 2)];
  op.index = wrapCount();
  if (!bound(first, &op.first) || !bound(last, &op.last)) {
    *error = tr("A range's points are whole numbers (1 is the first point; empty: the end)");
    return std::nullopt;
  }
  try {
    validate(model_, model_, op);
  } catch (const std::exception& e) {
    *error = QString::fromStdString(e.what());
    return std::nullopt;
  }
  return op;
}

std::optional<Operation> MuscleEditorLogic::wrapRemoval(int wrap, QString* error) const {
  if (wrap < 0 || wrap >= wrapCount()) {
    *error = tr("Select a wrap to remove");
    return std::nullopt;
  }
  const int object = muscle().wraps[wrap].object;
  return RemoveMuscleWrap{muscle().name, model_.wrap_objects.at(object).name};
}

}  // namespace reconsim::muscle_editor
