#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "reconsim/model/ScalarFunction.h"
#include "reconsim/model/Wrap.h"

namespace reconsim {

class MuscleModel;  // reconsim/model/muscles/MuscleModel.h

// A path point is active only while a coordinate lies inside [min, max] (SI units).
struct CoordinateRange {
  int coordinate = -1;
  double min = 0.0;
  double max = 0.0;
  bool operator==(const CoordinateRange& o) const {
    return coordinate == o.coordinate && min == o.min && max == o.max;
  }
};

// A point of a muscle's path, fixed in a segment's frame (metres). A via point with
// ranges counts only while every range holds (section 3.2.3, "wrapping points").
// One component of a moving path point's position as a function of a generalized
// coordinate (OpenSim's MovingPathPoint): position[axis] = function(q[coordinate]).
struct PointMotion {
  int function = -1;    // index into Model::functions (x in SI: radians or metres)
  int coordinate = -1;  // index into Model::coordinates
  bool operator==(const PointMotion& o) const {
    return function == o.function && coordinate == o.coordinate;
  }
};

struct PathPoint {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  int segment = -1;
  std::vector<CoordinateRange> ranges;
  // x, y, z: a component with a motion follows it; `position` holds the others (and,
  // for a moving component, its value at the model's default pose, for display).
  std::array<std::optional<PointMotion>, 3> moving;
  bool is_moving() const { return moving[0] || moving[1] || moving[2]; }
  bool operator==(const PathPoint& o) const {
    return position == o.position && segment == o.segment && ranges == o.ranges &&
           moving == o.moving;
  }
};

// The scalar parameters of the Hill-type muscle-tendon model (section 3.2.3).
enum class MuscleParameter {
  MaxForce,             // peak isometric force F0M, newtons
  OptimalFiberLength,   // l0M, metres
  TendonSlackLength,    // lsT, metres
  PennationAngle,       // alpha at optimal fiber length, radians
  Activation,           // 0..1
  MaxContractionVelocity,  // optimal fiber lengths per second
};
constexpr int kMuscleParameterCount = 6;
const char* to_string(MuscleParameter);  // the later dialect's keyword

enum class MuscleCurve {
  TendonForceLength,   // tendon strain -> force / F0M
  ActiveForceLength,   // fiber length / l0M -> force / F0M
  PassiveForceLength,  // fiber length / l0M -> force / F0M
  ForceVelocity,       // velocity -> force / F0M (unused by the isometric model)
};
constexpr int kMuscleCurveCount = 4;
const char* to_string(MuscleCurve);  // "tendon_force_length" ...

// A muscle-tendon actuator. Parameters and curves it does not set are inherited
// from the model's default muscle; they stay unset here so that a file written
// back keeps the inheritance.
struct Muscle {
  std::string name;
  std::vector<PathPoint> points;
  std::vector<std::string> groups;  // names, in file order
  // The wrap surfaces the path may pass over, in the order they are applied.
  std::vector<MuscleWrap> wraps;
  std::array<std::optional<double>, kMuscleParameterCount> parameters;
  std::array<std::optional<ScalarFunction>, kMuscleCurveCount> curves;
  // The muscle's own model (an OpenSim class with curves and an equilibrium of its
  // own, Millard 2012 or Thelen 2003), shared and never changed once built; none:
  // the Hill model on `curves`. Its `curves` are then its curves sampled, for
  // display and for formats that only hold curves.
  std::shared_ptr<const MuscleModel> model;
  // Numbers the files carry that the model does not use, kept so that nothing is
  // lost (the 1990 default muscle's `tendon_stress@max_force`, `tendon_elastic_modulus`).
  std::vector<std::pair<std::string, double>> extra_parameters;
  // Cut by a tenotomy (core/surgery): the muscle keeps its path, length and moment
  // arms but carries no force. Not part of the SIMM files.
  bool tenotomized = false;

  const std::optional<double>& parameter(MuscleParameter p) const {
    return parameters[static_cast<int>(p)];
  }
  std::optional<double>& parameter(MuscleParameter p) { return parameters[static_cast<int>(p)]; }
  const std::optional<ScalarFunction>& curve(MuscleCurve c) const {
    return curves[static_cast<int>(c)];
  }
  std::optional<ScalarFunction>& curve(MuscleCurve c) { return curves[static_cast<int>(c)]; }
};

}  // namespace reconsim
