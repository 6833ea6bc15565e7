#include "reconsim/surgery/operations/OperationSupport.h"

#include <cmath>
#include <stdexcept>

#include "reconsim/model/NameSuggestion.h"

namespace reconsim::operations {

void fail(const std::string& message) { throw std::invalid_argument(message); }

int muscle_index(const Model& model, const std::string& name) {
  const int m = model.find_muscle(name);
  if (m < 0) fail(unknown_name_message(model, ModelNameKind::Muscle, name));
  return m;
}

int segment_index(const Model& model, const std::string& name) {
  const int s = model.find_segment(name);
  if (s < 0) fail(unknown_name_message(model, ModelNameKind::Segment, name));
  return s;
}

int coordinate_index(const Model& model, const std::string& name) {
  const int c = model.find_coordinate(name);
  if (c < 0) fail(unknown_name_message(model, ModelNameKind::Coordinate, name));
  return c;
}

int joint_index(const Model& model, const std::string& name) {
  const int j = model.find_joint(name);
  if (j < 0) fail("unknown joint '" + name + "'");
  return j;
}

int function_index(const Model& model, const std::string& name) {
  const int f = model.find_function(name);
  if (f < 0) fail("unknown kinematic function '" + name + "'");
  return f;
}

void check_finite(double value, const std::string& what) {
  if (!std::isfinite(value)) fail(what + " is not a finite number");
}

void check_finite(const Eigen::Vector3d& v, const std::string& what) {
  if (!v.allFinite()) fail(what + " is not a finite point");
}

bool is_rotational(const Model& model, int coordinate) {
  return model.coordinates[coordinate].kind == CoordinateKind::Rotational;
}

std::string lua_vector(const Eigen::Vector3d& v) {
  return "{" + lua_number(v.x()) + ", " + lua_number(v.y()) + ", " + lua_number(v.z()) + "}";
}

std::string lua_index(int index) { return std::to_string(index + 1); }

}  // namespace reconsim::operations
