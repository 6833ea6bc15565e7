#include "reconsim/surgery/operations/WrapOps.h"

#include <cmath>
#include <utility>
#include <vector>

#include "reconsim/model/NameSuggestion.h"

namespace reconsim::operations {

namespace {

ModelPart the_object(const Model& model, const std::string& object) {
  return ModelPart{ModelPart::Kind::WrapObject, model.find_wrap_object(object)};
}

ModelPart the_muscle(const Model& model, const std::string& muscle) {
  return ModelPart{ModelPart::Kind::Muscle, model.find_muscle(muscle)};
}

// A bound as stored: below 1 means the first or the last point, kept as -1.
int stored_bound(int bound) { return bound < 1 ? -1 : bound; }

// The range's points once its defaults are filled in, 1-based.
std::pair<int, int> filled_range(int first, int last, int point_count) {
  return {first < 1 ? 1 : first, last < 1 ? point_count : last};
}

std::string range_text(int first, int last) {
  return "{" + std::to_string(stored_bound(first)) + ", " + std::to_string(stored_bound(last)) +
         "}";
}

// Fails unless `object` (of `shape`) may be given the sizes the operation sets: a size
// its shape does not have is a mistake the user should hear of.
void check_size_fields(const WrapObject& object, const SetWrapSize& op) {
  const bool sphere = object.shape == WrapShape::Sphere;
  const bool cylinder = object.shape == WrapShape::Cylinder;
  const bool ellipsoid = object.shape == WrapShape::Ellipsoid;
  const bool torus = object.shape == WrapShape::Torus;
  auto refuse = [&](const char* size) {
    const char* has = sphere     ? "radius"
                      : cylinder ? "radius and length"
                      : ellipsoid ? "dimensions"
                                  : "inner_radius and outer_radius";
    fail("wrap object " + object.name + " is a " + to_string(object.shape) + ": it has no " +
         size + " (its sizes: " + has + ")");
  };
  if (op.radius && !(sphere || cylinder)) refuse("radius");
  if (op.length && !cylinder) refuse("length");
  if (op.dimensions && !ellipsoid) refuse("dimensions");
  if (op.inner_radius && !torus) refuse("inner_radius");
  if (op.outer_radius && !torus) refuse("outer_radius");
  if (!op.radius && !op.length && !op.dimensions && !op.inner_radius && !op.outer_radius) {
    fail("set_wrap_size of " + object.name + " names no size");
  }
}

WrapObject resized(const WrapObject& object, const SetWrapSize& op) {
  WrapObject o = object;
  if (op.radius) o.radius = *op.radius;
  if (op.length) o.length = *op.length;
  if (op.dimensions) o.dimensions = *op.dimensions;
  if (op.inner_radius) o.inner_radius = *op.inner_radius;
  if (op.outer_radius) o.outer_radius = *op.outer_radius;
  return o;
}

WrapObject placed(const Model& model, const WrapObject& object, const SetWrapPlacement& op) {
  WrapObject o = object;
  if (op.segment) o.segment = model.find_segment(*op.segment);
  if (op.translation) o.translation = *op.translation;
  if (op.rotation) o.xyz_body_rotation = *op.rotation;
  return o;
}

std::string lua_degrees_vector(const Eigen::Vector3d& radians) {
  return "{" + lua_degrees(radians.x()) + ", " + lua_degrees(radians.y()) + ", " +
         lua_degrees(radians.z()) + "}";
}

// The wrap's entry in the muscle's list, or -1.
int listed_wrap(const Muscle& muscle, int object) {
  for (std::size_t w = 0; w < muscle.wraps.size(); ++w) {
    if (muscle.wraps[w].object == object) return static_cast<int>(w);
  }
  return -1;
}

}  // namespace

int wrap_object_index(const Model& model, const std::string& name) {
  const int w = model.find_wrap_object(name);
  if (w < 0) {
    std::vector<std::string> names;
    for (const WrapObject& o : model.wrap_objects) names.push_back(o.name);
    std::string message = unknown_name_message("wrap object", name, names);
    if (names.empty()) message += " (the model has no wrap objects)";
    fail(message);
  }
  return w;
}

// ---- AddMuscleWrap -----------------------------------------------------------

void validate(const Model& model, const OperationContext&, const AddMuscleWrap& op) {
  const Muscle& m = model.muscles[muscle_index(model, op.muscle)];
  const int object = wrap_object_index(model, op.object);
  if (listed_wrap(m, object) >= 0) {
    fail("muscle " + op.muscle + " already wraps over " + op.object);
  }
  if (op.index < 0 || op.index > static_cast<int>(m.wraps.size())) {
    fail("a wrap of muscle " + op.muscle + " cannot be put at position " +
         std::to_string(op.index + 1) + " (it has " + std::to_string(m.wraps.size()) +
         " wraps)");
  }
  const int n = static_cast<int>(m.points.size());
  const auto [first, last] = filled_range(op.first, op.last, n);
  if (first > n || last > n || first >= last) {
    fail("the range " + range_text(op.first, op.last) + " of " + op.object + " on muscle " +
         op.muscle + " is not within its points 1.." + std::to_string(n) +
         " with the first before the last (-1 means the first or the last point)");
  }
}
void apply(Model& model, const OperationContext&, const AddMuscleWrap& op) {
  Muscle& m = model.muscles[model.find_muscle(op.muscle)];
  MuscleWrap wrap;
  wrap.object = model.find_wrap_object(op.object);
  wrap.method = op.method;
  wrap.first = stored_bound(op.first);
  wrap.last = stored_bound(op.last);
  m.wraps.insert(m.wraps.begin() + op.index, wrap);
}
ModelPart part_changed(const Model& model, const AddMuscleWrap& op) {
  return the_muscle(model, op.muscle);
}
std::string lua_line(const Model&, const AddMuscleWrap& op) {
  return "m:add_wrap(" + lua_quoted(op.muscle) + ", {object = " + lua_quoted(op.object) +
         ", method = " + lua_quoted(to_string(op.method)) +
         ", range = " + range_text(op.first, op.last) + ", position = " + lua_index(op.index) +
         "})";
}

// ---- RemoveMuscleWrap --------------------------------------------------------

void validate(const Model& model, const OperationContext&, const RemoveMuscleWrap& op) {
  const Muscle& m = model.muscles[muscle_index(model, op.muscle)];
  const int object = wrap_object_index(model, op.object);
  if (listed_wrap(m, object) < 0) {
    fail("muscle " + op.muscle + " does not wrap over " + op.object);
  }
}
void apply(Model& model, const OperationContext&, const RemoveMuscleWrap& op) {
  Muscle& m = model.muscles[model.find_muscle(op.muscle)];
  m.wraps.erase(m.wraps.begin() + listed_wrap(m, model.find_wrap_object(op.object)));
}
ModelPart part_changed(const Model& model, const RemoveMuscleWrap& op) {
  return the_muscle(model, op.muscle);
}
std::string lua_line(const Model&, const RemoveMuscleWrap& op) {
  return "m:remove_wrap(" + lua_quoted(op.muscle) + ", " + lua_quoted(op.object) + ")";
}

// ---- SetWrapSize -------------------------------------------------------------

void validate(const Model& model, const OperationContext&, const SetWrapSize& op) {
  const WrapObject& object = model.wrap_objects[wrap_object_index(model, op.object)];
  check_size_fields(object, op);
  const std::string problem = wrap_object_problem(resized(object, op));
  if (!problem.empty()) fail("wrap object " + op.object + ": " + problem);
}
void apply(Model& model, const OperationContext&, const SetWrapSize& op) {
  WrapObject& object = model.wrap_objects[model.find_wrap_object(op.object)];
  object = resized(object, op);
}
ModelPart part_changed(const Model& model, const SetWrapSize& op) {
  return the_object(model, op.object);
}
std::string lua_line(const Model&, const SetWrapSize& op) {
  std::vector<std::string> fields;
  if (op.radius) fields.push_back("radius = " + lua_number(*op.radius));
  if (op.length) fields.push_back("length = " + lua_number(*op.length));
  if (op.dimensions) fields.push_back("dimensions = " + lua_vector(*op.dimensions));
  if (op.inner_radius) fields.push_back("inner_radius = " + lua_number(*op.inner_radius));
  if (op.outer_radius) fields.push_back("outer_radius = " + lua_number(*op.outer_radius));
  std::string line = "m:set_wrap_size(" + lua_quoted(op.object) + ", {";
  for (std::size_t i = 0; i < fields.size(); ++i) line += (i ? ", " : "") + fields[i];
  return line + "})";
}

// ---- SetWrapPlacement --------------------------------------------------------

void validate(const Model& model, const OperationContext&, const SetWrapPlacement& op) {
  const WrapObject& object = model.wrap_objects[wrap_object_index(model, op.object)];
  if (op.segment) segment_index(model, *op.segment);
  if (op.translation) check_finite(*op.translation, "the translation of " + op.object);
  if (op.rotation) check_finite(*op.rotation, "the rotation of " + op.object);
  if (!op.segment && !op.translation && !op.rotation) {
    fail("set_wrap_placement of " + op.object + " names no segment, translation or rotation");
  }
  const std::string problem = wrap_object_problem(placed(model, object, op));
  if (!problem.empty()) fail("wrap object " + op.object + ": " + problem);
}
void apply(Model& model, const OperationContext&, const SetWrapPlacement& op) {
  WrapObject& object = model.wrap_objects[model.find_wrap_object(op.object)];
  object = placed(model, object, op);
}
ModelPart part_changed(const Model& model, const SetWrapPlacement& op) {
  return the_object(model, op.object);
}
std::string lua_line(const Model&, const SetWrapPlacement& op) {
  std::vector<std::string> fields;
  if (op.segment) fields.push_back("segment = " + lua_quoted(*op.segment));
  if (op.translation) fields.push_back("translation = " + lua_vector(*op.translation));
  if (op.rotation) fields.push_back("rotation = " + lua_degrees_vector(*op.rotation));
  std::string line = "m:set_wrap_placement(" + lua_quoted(op.object) + ", {";
  for (std::size_t i = 0; i < fields.size(); ++i) line += (i ? ", " : "") + fields[i];
  return line + "})";
}

// ---- SetWrapQuadrant ---------------------------------------------------------

void validate(const Model& model, const OperationContext&, const SetWrapQuadrant& op) {
  wrap_object_index(model, op.object);
  WrapQuadrant quadrant;
  if (!parse_wrap_quadrant(op.quadrant, quadrant)) {
    fail("unknown quadrant '" + op.quadrant + "' for wrap object " + op.object +
         " (use all, x, -x, y, -y, z or -z)");
  }
}
void apply(Model& model, const OperationContext&, const SetWrapQuadrant& op) {
  WrapQuadrant quadrant;
  parse_wrap_quadrant(op.quadrant, quadrant);
  model.wrap_objects[model.find_wrap_object(op.object)].quadrant = quadrant;
}
ModelPart part_changed(const Model& model, const SetWrapQuadrant& op) {
  return the_object(model, op.object);
}
std::string lua_line(const Model&, const SetWrapQuadrant& op) {
  return "m:set_wrap_quadrant(" + lua_quoted(op.object) + ", " + lua_quoted(op.quadrant) + ")";
}

// ---- SetWrapActive -----------------------------------------------------------

void validate(const Model& model, const OperationContext&, const SetWrapActive& op) {
  wrap_object_index(model, op.object);
}
void apply(Model& model, const OperationContext&, const SetWrapActive& op) {
  model.wrap_objects[model.find_wrap_object(op.object)].active = op.active;
}
ModelPart part_changed(const Model& model, const SetWrapActive& op) {
  return the_object(model, op.object);
}
std::string lua_line(const Model&, const SetWrapActive& op) {
  return "m:set_wrap_active(" + lua_quoted(op.object) + ", " + (op.active ? "true" : "false") +
         ")";
}

// ---- path points and the wraps' ranges -----------------------------------------

void shift_wrap_ranges_for_insertion(Muscle& muscle, int index) {
  const int inserted = index + 1;  // the new point's 1-based number
  for (MuscleWrap& wrap : muscle.wraps) {
    if (wrap.first >= inserted) ++wrap.first;
    if (wrap.last >= inserted) ++wrap.last;
  }
}

namespace {

MuscleWrap after_deletion(MuscleWrap wrap, int deleted) {
  if (wrap.first > deleted) --wrap.first;  // on the deleted point: the next one takes its number
  if (wrap.last >= deleted) --wrap.last;   // on it: the one before
  return wrap;
}

}  // namespace

void check_wrap_ranges_for_deletion(const Model& model, const Muscle& muscle, int index) {
  const int deleted = index + 1;
  const int n = static_cast<int>(muscle.points.size()) - 1;
  for (const MuscleWrap& wrap : muscle.wraps) {
    if (wrap.first < 1 && wrap.last < 1) continue;
    const MuscleWrap shifted = after_deletion(wrap, deleted);
    const auto [first, last] = filled_range(shifted.first, shifted.last, n);
    if (first >= last) {
      fail("deleting point " + std::to_string(deleted) + " of " + muscle.name +
           " would leave the range " + range_text(wrap.first, wrap.last) + " of its wrap over " +
           model.wrap_objects[wrap.object].name +
           " without a segment of the path: remove the wrap or widen its range first");
    }
  }
}

void shift_wrap_ranges_for_deletion(Muscle& muscle, int index) {
  for (MuscleWrap& wrap : muscle.wraps) wrap = after_deletion(wrap, index + 1);
}

}  // namespace reconsim::operations
