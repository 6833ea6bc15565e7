// The musculoskeletal model: the description only (segments, coordinates, joints,
// kinematic functions, muscles and groups). Values that change with the pose live
// in State; every evaluation is f(const Model&, State&).
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "reconsim/model/BoneMesh.h"
#include "reconsim/model/Coordinate.h"
#include "reconsim/model/Joint.h"
#include "reconsim/model/Muscle.h"
#include "reconsim/model/ScalarFunction.h"
#include "reconsim/model/Segment.h"
#include "reconsim/model/Wrap.h"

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
  // Wrap surfaces, each on a segment; muscles name them in Muscle::wraps.
  std::vector<WrapObject> wrap_objects;

  // Bone surfaces made in this session that are not (yet) files: an osteotomy's two
  // fragments, keyed by the bone file name their segment lists ("bones/r_femur_cut.asc").
  // A made bone is used in preference to a file of that name; save_model writes each
  // beside the joint file, after which the saved model finds them as ordinary bone
  // files. Shared and immutable, so copying a model (undo, previews) is cheap.
  std::map<std::string, std::shared_ptr<const BoneMesh>> made_bones;

  // The folder the model's files were read from (load_model sets it; empty for a model
  // built in code). Relative bone files are found there. Not part of the description:
  // not written, not compared.
  std::string folder;

  // Look-ups by name; -1 when absent.
  int find_segment(const std::string& name) const;
  int find_coordinate(const std::string& name) const;
  int find_joint(const std::string& name) const;
  int find_function(const std::string& name) const;
  int find_muscle(const std::string& name) const;
  int find_group(const std::string& name) const;
  int find_wrap_object(const std::string& name) const;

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
