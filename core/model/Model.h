// The musculoskeletal model: the description only (segments, coordinates, joints,
// kinematic functions, muscles and groups). Values that change with the pose live
// in State; every evaluation is f(const Model&, State&).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "model/Coordinate.h"
#include "model/Joint.h"
#include "model/Muscle.h"
#include "model/ScalarFunction.h"
#include "model/Segment.h"

namespace reconsim {

struct KinematicFunction {
  std::string name;  // "f1"
  ScalarFunction curve;
};

struct MuscleGroup {
  std::string name;
  std::vector<int> muscles;  // indices into Model::muscles, in file order
};

class Model {
 public:
  std::string name;
  std::string length_units = "meters";
  std::string force_units = "newtons";
  std::string bone_path;  // folder the bone files are relative to, if the file names one

  std::vector<Segment> segments;
  std::vector<Coordinate> coordinates;
  std::vector<Joint> joints;
  std::vector<KinematicFunction> functions;
  std::optional<Muscle> default_muscle;
  std::vector<Muscle> muscles;
  std::vector<MuscleGroup> groups;

  // Look-ups by name; -1 when absent.
  int find_segment(const std::string& name) const;
  int find_coordinate(const std::string& name) const;
  int find_joint(const std::string& name) const;
  int find_function(const std::string& name) const;
  int find_muscle(const std::string& name) const;
  int find_group(const std::string& name) const;

  // A muscle's parameter or curve with inheritance from the default muscle applied.
  // Parameters fall back to the built-in defaults below when neither sets them;
  // a curve set by neither is nullptr.
  double parameter(int muscle, MuscleParameter p) const;
  const ScalarFunction* curve(int muscle, MuscleCurve c) const;

  // Rebuilds `groups` from the muscles' group names (first appearance order).
  void rebuild_groups();

  // Built-in values used when neither a muscle nor the default muscle sets one.
  static double builtin_parameter(MuscleParameter p);
};

}  // namespace reconsim
