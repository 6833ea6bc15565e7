// The muscle editor's logic, without widgets (Slicer's module logic): for one muscle
// of a model, the texts the editor shows in display units, and the operations its
// edits become (a typed position, steps, a new or deleted point, a segment, a range,
// a parameter, attaching a point to its bone, a wrap added or removed), or the reason
// an edit is refused. The
// widget shows these and forwards the operations to the session; this class holds no
// widgets, so it is tested without a window.
//
// Display units: millimetres for positions and lengths, degrees for angles (pennation,
// a rotational coordinate's range), newtons for force. Path point indices are 0-based
// (1-based in Lua).
#pragma once

#include <QCoreApplication>
#include <QString>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "reconsim/model/Model.h"
#include "reconsim/model/State.h"
#include "reconsim/surgery/Operation.h"

namespace reconsim::muscle_editor {

// A muscle parameter as the editor shows it.
struct ParameterField {
  MuscleParameter parameter;
  const char* name;   // the later dialect's keyword and Lua field ("max_force")
  const char* label;  // "Peak force (N)"
  double scale;       // display units per SI unit
  const char* unit;   // of the API field (docs/glossary.md)
};

// A new path point and the index it will have.
struct PointAddition {
  Operation operation;
  int index = -1;
};

class MuscleEditorLogic {
  Q_DECLARE_TR_FUNCTIONS(MuscleEditorLogic)

 public:
  static constexpr int kParameterCount = 5;
  // The parameters the editor shows, in its order.
  static const std::array<ParameterField, kParameterCount>& parameterFields();
  static QString parameterLabel(int parameter);
  // Names the field as scripts and files have it ("Lua: muscle.max_force (N)").
  static QString parameterToolTip(int parameter);
  // Display units per SI unit of a coordinate: degrees, or millimetres.
  static double coordinateScale(const Coordinate& coordinate);
  static QString coordinateUnit(const Coordinate& coordinate);  // "deg" or "mm"
  // How the editor writes a number (ten significant digits). A field still holding
  // this text was not changed by the user, even where the text is rounded.
  static QString shown(double value);

  // Why an edit of a point cannot be made when none (or no coordinate) is chosen;
  // also when no muscle is shown, which the widget reports without a logic.
  static QString selectPointToDelete();
  static QString selectPointToAttach();
  static QString selectPointAndCoordinate();

  // `muscle` indexes model.muscles and must be valid; the model must outlive this.
  MuscleEditorLogic(const Model& model, int muscle);

  const Muscle& muscle() const { return model_.muscles[muscle_]; }
  int pointCount() const { return static_cast<int>(muscle().points.size()); }

  // The point table's row: segment, x, y, z (mm, two decimals), and the ranges
  // ("knee_angle -90..0; ...").
  std::array<QString, 5> pointRow(int point) const;
  // A position field (mm, as typed values are compared).
  QString positionText(int point, int axis) const;
  QString parameterText(int parameter) const;
  // The point's range on coordinate `coordinate` in display units; empty texts when
  // it has none there.
  std::array<QString, 2> rangeTexts(int point, int coordinate) const;

  // A typed position (mm) as a MovePathPoint. A field left as shown keeps the exact
  // value. Nothing, with `error` empty, when no field changed (focus left a field);
  // nothing, with `error` set, when a field is not a number.
  std::optional<Operation> positionEdit(int point, const std::array<QString, 3>& typed,
                                        QString* error) const;
  // Moves of `points` by `stepMillimetres` along `axis` of their segments, in the
  // direction's sign, one operation each. Empty, with `error` set, when no point is
  // given.
  std::vector<Operation> stepMoves(const std::vector<int>& points, int axis, int direction,
                                   double stepMillimetres, QString* error) const;
  // The point put on another segment (a tendon transfer); nothing when it is there.
  std::optional<Operation> segmentChange(int point, int segment) const;
  // A new point halfway between `current` (or the first point, -1) and the next one
  // (for the last point: the one before), where the two are at the pose `state`, in
  // `current`'s segment. Nothing when the muscle has fewer than two points.
  std::optional<PointAddition> pointAddition(int current, const State& state) const;
  // Deleting a point; nothing, with `error` set, when no point (-1) is chosen.
  std::optional<Operation> pointDeletion(int point, QString* error) const;
  // The point moved to the nearest place on its segment's bone, whose files are read
  // now from the model's folders (`modelFolder`: the joint file's). Nothing, with
  // `error` set, when no point is chosen or the bone cannot be read.
  std::optional<Operation> boneAttachment(int point, const std::string& modelFolder,
                                          QString* error) const;
  // A typed range (display units) on `coordinate`, and clearing it. Nothing, with
  // `error` set, when no point or coordinate (-1) is chosen or a bound is no number.
  std::optional<Operation> rangeEdit(int point, int coordinate, const QString& min,
                                     const QString& max, QString* error) const;
  std::optional<Operation> rangeClear(int point, int coordinate, QString* error) const;
  // A typed parameter (display units); nothing with `error` empty when it is as
  // shown, with `error` set when it is not a number.
  std::optional<Operation> parameterEdit(int parameter, const QString& typed,
                                         QString* error) const;
  // Back to the muscle as loaded.
  Operation restore() const;

  // The muscle's wraps, in the order they apply.
  int wrapCount() const { return static_cast<int>(muscle().wraps.size()); }
  // The wrap table's row: the object's name, its shape ("cylinder"), the method and
  // the range ("2..5"; "all" for the whole path, "1..end", "start..4").
  std::array<QString, 4> wrapRow(int wrap) const;
  // The model's wrap objects the muscle does not wrap over yet (indices into
  // Model::wrap_objects), in model order: what "Add wrap" offers.
  std::vector<int> wrapObjectsToAdd() const;
  // A new wrap over `object` (an index into Model::wrap_objects, -1 for none chosen)
  // after the muscle's last, with `method` (0 hybrid, 1 midpoint, 2 axial) and the
  // typed range's first and last points (1-based; empty for the path's ends).
  // Nothing, with `error` set, when no object is chosen, a bound is not a whole
  // number, or the operation is refused (its reason, which the widget shows).
  std::optional<Operation> wrapAddition(int object, int method, const QString& first,
                                        const QString& last, QString* error) const;
  // Removing wrap `wrap` (its row); nothing, with `error` set, when none (-1) is chosen.
  std::optional<Operation> wrapRemoval(int wrap, QString* error) const;

 private:
  const Model& model_;
  int muscle_;
};

}  // namespace reconsim::muscle_editor
