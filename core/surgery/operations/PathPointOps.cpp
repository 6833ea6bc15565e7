#include "reconsim/surgery/operations/PathPointOps.h"

#include "reconsim/surgery/operations/WrapOps.h"

#include <utility>
#include <vector>

namespace reconsim::operations {

namespace {

void check_point_index(const Muscle& muscle, int index) {
  if (index < 0 || index >= static_cast<int>(muscle.points.size())) {
    fail("muscle " + muscle.name + " has no point " + std::to_string(index + 1) + " (it has " +
         std::to_string(muscle.points.size()) + ")");
  }
}

bool is_end(const Muscle& muscle, int index) {
  return index == 0 || index + 1 == static_cast<int>(muscle.points.size());
}

// Every path point operation replaces its muscle as a whole.
ModelPart the_muscle(const Model& model, const std::string& muscle) {
  return ModelPart{ModelPart::Kind::Muscle, model.find_muscle(muscle)};
}

}  // namespace

// ---- AddPathPoint ------------------------------------------------------------

void validate(const Model& model, const OperationContext&, const AddPathPoint& op) {
  const Muscle& m = model.muscles[muscle_index(model, op.muscle)];
  if (op.index < 0 || op.index > static_cast<int>(m.points.size())) {
    fail("a point of muscle " + op.muscle + " cannot be added at " + std::to_string(op.index + 1) +
         " (it has " + std::to_string(m.points.size()) + " points)");
  }
  segment_index(model, op.segment);
  check_finite(op.position, "the new point");
}
void apply(Model& model, const OperationContext&, const AddPathPoint& op) {
  // On a copy of the muscle, so that nothing is half done if anything throws.
  Muscle m = model.muscles[model.find_muscle(op.muscle)];
  PathPoint point;
  point.position = op.position;
  point.segment = model.find_segment(op.segment);
  m.points.insert(m.points.begin() + op.index, point);
  shift_wrap_ranges_for_insertion(m, op.index);  // the wraps keep acting on the same points
  model.muscles[model.find_muscle(op.muscle)] = std::move(m);
}
ModelPart part_changed(const Model& model, const AddPathPoint& op) {
  return the_muscle(model, op.muscle);
}
std::string lua_line(const Model&, const AddPathPoint& op) {
  return "m:add_point(" + lua_quoted(op.muscle) + ", " + lua_index(op.index) +
         ", {segment = " + lua_quoted(op.segment) + ", point = " + lua_vector(op.position) + "})";
}

// ---- MovePathPoint -----------------------------------------------------------

void validate(const Model& model, const OperationContext&, const MovePathPoint& op) {
  const Muscle& m = model.muscles[muscle_index(model, op.muscle)];
  check_point_index(m, op.index);
  check_finite(op.position, "the point");
}
void apply(Model& model, const OperationContext&, const MovePathPoint& op) {
  model.muscles[model.find_muscle(op.muscle)].points[op.index].position = op.position;
}
ModelPart part_changed(const Model& model, const MovePathPoint& op) {
  return the_muscle(model, op.muscle);
}
std::string lua_line(const Model&, const MovePathPoint& op) {
  return "m:move_point(" + lua_quoted(op.muscle) + ", " + lua_index(op.index) + ", " +
         lua_vector(op.position) + ")";
}

// ---- DeletePathPoint ---------------------------------------------------------

void validate(const Model& model, const OperationContext&, const DeletePathPoint& op) {
  const Muscle& m = model.muscles[muscle_index(model, op.muscle)];
  check_point_index(m, op.index);
  const int n = static_cast<int>(m.points.size());
  if (n <= 2) fail("muscle " + op.muscle + " must keep at least 2 points");
  if ((op.index == 0 && !m.points[1].ranges.empty()) ||
      (op.index == n - 1 && !m.points[n - 2].ranges.empty())) {
    fail("deleting point " + std::to_string(op.index + 1) + " of " + op.muscle +
         " would end the path at a point with a range");
  }
  check_wrap_ranges_for_deletion(model, m, op.index);
}
void apply(Model& model, const OperationContext&, const DeletePathPoint& op) {
  Muscle& m = model.muscles[model.find_muscle(op.muscle)];
  m.points.erase(m.points.begin() + op.index);
  shift_wrap_ranges_for_deletion(m, op.index);
}
ModelPart part_changed(const Model& model, const DeletePathPoint& op) {
  return the_muscle(model, op.muscle);
}
std::string lua_line(const Model&, const DeletePathPoint& op) {
  return "m:delete_point(" + lua_quoted(op.muscle) + ", " + lua_index(op.index) + ")";
}

// ---- SetPointSegment ---------------------------------------------------------

void validate(const Model& model, const OperationContext&, const SetPointSegment& op) {
  const Muscle& m = model.muscles[muscle_index(model, op.muscle)];
  check_point_index(m, op.index);
  segment_index(model, op.segment);
}
void apply(Model& model, const OperationContext&, const SetPointSegment& op) {
  model.muscles[model.find_muscle(op.muscle)].points[op.index].segment =
      model.find_segment(op.segment);
}
ModelPart part_changed(const Model& model, const SetPointSegment& op) {
  return the_muscle(model, op.muscle);
}
std::string lua_line(const Model&, const SetPointSegment& op) {
  return "m:set_point_segment(" + lua_quoted(op.muscle) + ", " + lua_index(op.index) + ", " +
         lua_quoted(op.segment) + ")";
}

// ---- SetPointRange -----------------------------------------------------------

void validate(const Model& model, const OperationContext&, const SetPointRange& op) {
  const Muscle& m = model.muscles[muscle_index(model, op.muscle)];
  check_point_index(m, op.index);
  coordinate_index(model, op.coordinate);
  if (is_end(m, op.index)) {
    fail("point " + std::to_string(op.index + 1) + " of " + op.muscle +
         " is an end of the path and cannot have a range");
  }
  check_finite(op.min, "the range's minimum");
  check_finite(op.max, "the range's maximum");
  if (!(op.min <= op.max)) fail("a range's minimum must not exceed its maximum");
}
void apply(Model& model, const OperationContext&, const SetPointRange& op) {
  const int c = model.find_coordinate(op.coordinate);
  auto ranges = model.muscles[model.find_muscle(op.muscle)].points[op.index].ranges;
  bool replaced = false;
  for (CoordinateRange& r : ranges) {
    if (r.coordinate == c) {
      r.min = op.min;
      r.max = op.max;
      replaced = true;
      break;
    }
  }
  if (!replaced) ranges.push_back({c, op.min, op.max});
  model.muscles[model.find_muscle(op.muscle)].points[op.index].ranges = std::move(ranges);
}
ModelPart part_changed(const Model& model, const SetPointRange& op) {
  return the_muscle(model, op.muscle);
}
std::string lua_line(const Model& model, const SetPointRange& op) {
  const int c = model.find_coordinate(op.coordinate);
  const bool degrees = c >= 0 && is_rotational(model, c);
  auto number = [&](double v) { return degrees ? lua_degrees(v) : lua_number(v); };
  return "m:set_point_range(" + lua_quoted(op.muscle) + ", " + lua_index(op.index) + ", " +
         lua_quoted(op.coordinate) + ", " + number(op.min) + ", " + number(op.max) + ")";
}

// ---- ClearPointRange ---------------------------------------------------------

void validate(const Model& model, const OperationContext&, const ClearPointRange& op) {
  const Muscle& m = model.muscles[muscle_index(model, op.muscle)];
  check_point_index(m, op.index);
  if (op.coordinate.empty()) return;
  const int c = coordinate_index(model, op.coordinate);
  for (const CoordinateRange& r : m.points[op.index].ranges) {
    if (r.coordinate == c) return;
  }
  fail("point " + std::to_string(op.index + 1) + " of " + op.muscle + " has no range on " +
       op.coordinate);
}
void apply(Model& model, const OperationContext&, const ClearPointRange& op) {
  auto& ranges = model.muscles[model.find_muscle(op.muscle)].points[op.index].ranges;
  if (op.coordinate.empty()) {
    ranges.clear();
    return;
  }
  const int c = model.find_coordinate(op.coordinate);
  for (auto it = ranges.begin(); it != ranges.end(); ++it) {
    if (it->coordinate == c) {
      ranges.erase(it);
      return;
    }
  }
}
ModelPart part_changed(const Model& model, const ClearPointRange& op) {
  return the_muscle(model, op.muscle);
}
std::string lua_line(const Model&, const ClearPointRange& op) {
  std::string line = "m:clear_point_range(" + lua_quoted(op.muscle) + ", " + lua_index(op.index);
  if (!op.coordinate.empty()) line += ", " + lua_quoted(op.coordinate);
  return line + ")";
}

// ---- TendonTransfer ----------------------------------------------------------

void validate(const Model& model, const OperationContext&, const TendonTransfer& op) {
  const Muscle& m = model.muscles[muscle_index(model, op.muscle)];
  segment_index(model, op.segment);
  const std::size_t count = op.points.empty() ? 1 : op.points.size();
  if (op.positions.size() != count) {
    fail("a transfer needs one position per moved point (" + std::to_string(count) + " points, " +
         std::to_string(op.positions.size()) + " positions)");
  }
  for (std::size_t i = 0; i < op.points.size(); ++i) {
    check_point_index(m, op.points[i]);
    for (std::size_t k = 0; k < i; ++k) {
      if (op.points[k] == op.points[i]) {
        fail("point " + std::to_string(op.points[i] + 1) + " is listed twice");
      }
    }
  }
  for (const Eigen::Vector3d& p : op.positions) check_finite(p, "a transferred point");
}
void apply(Model& model, const OperationContext&, const TendonTransfer& op) {
  Muscle m = model.muscles[model.find_muscle(op.muscle)];
  const int segment = model.find_segment(op.segment);
  std::vector<int> points = op.points;
  if (points.empty()) points.push_back(static_cast<int>(m.points.size()) - 1);
  for (std::size_t i = 0; i < points.size(); ++i) {
    m.points[points[i]].segment = segment;
    m.points[points[i]].position = op.positions[i];
  }
  model.muscles[model.find_muscle(op.muscle)] = std::move(m);
}
ModelPart part_changed(const Model& model, const TendonTransfer& op) {
  return the_muscle(model, op.muscle);
}
std::string lua_line(const Model&, const TendonTransfer& op) {
  std::string line = "m:transfer(" + lua_quoted(op.muscle) + ", {segment = " +
                     lua_quoted(op.segment);
  if (op.points.empty()) {
    line += ", point = " +
            (op.positions.empty() ? std::string("{}") : lua_vector(op.positions.front()));
  } else {
    line += ", points = {";
    for (std::size_t i = 0; i < op.points.size(); ++i) {
      line += (i ? ", " : "") + lua_index(op.points[i]);
    }
    line += "}, positions = {";
    for (std::size_t i = 0; i < op.positions.size(); ++i) {
      line += (i ? ", " : "") + lua_vector(op.positions[i]);
    }
    line += "}";
  }
  return line + "})";
}

}  // namespace reconsim::operations
