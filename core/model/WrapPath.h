// The path of a muscle that wraps: which wrap surfaces it touches at a pose, where
// its tangent points are, and the polyline drawn along it. The length and moment
// arms themselves come from MusclePath.h, which takes the wraps into account.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "reconsim/model/Model.h"
#include "reconsim/model/State.h"

namespace reconsim {

// A wrap the path touches at the state's pose, in the root segment's frame.
struct WrapContact {
  int wrap = -1;    // index into the muscle's Muscle::wraps
  int object = -1;  // index into Model::wrap_objects
  int after_point = -1;  // the path point (index into Muscle::points) the wrap follows
  Eigen::Vector3d r1 = Eigen::Vector3d::Zero();
  Eigen::Vector3d r2 = Eigen::Vector3d::Zero();
  double arc = 0.0;  // metres on the surface
};

// The wraps a muscle's path touches, in path order. Needs update_kinematics().
std::vector<WrapContact> wrap_contacts(const Model& model, int muscle, const State& state);

// The path as drawn, in the root frame: the active points, with each touched wrap's
// arc as points on its surface about `spacing` metres apart. Needs update_kinematics().
void muscle_path_polyline(const Model& model, int muscle, const State& state,
                          std::vector<Eigen::Vector3d>& out, double spacing = 0.002);

}  // namespace reconsim
