// A muscle's path with its wraps applied at one pose: which wraps touch, on which
// segment of the path, with which tangent points, iterated to a consistent solution
// where several wraps meet. Fixed-size storage, so a pose allocates nothing.
// Internal to core/model: MusclePath.cpp (length, moment arms) and WrapPath.cpp
// (contacts, drawing) read it. docs/wrapping.md describes the rules.
#pragma once

#include <Eigen/Core>

#include "reconsim/model/Model.h"
#include "reconsim/model/State.h"
#include "reconsim/model/wrap/WrapShapes.h"

namespace reconsim::wrap {

constexpr int kMaxPathWraps = 8;
constexpr int kMaxPathEntries = 56;  // active points plus one entry per touching wrap
constexpr int kMaxPathNodes = kMaxPathEntries + kMaxPathWraps;

// One wrap of the muscle at this pose.
struct PathWrap {
  bool on = false;  // touches: its two tangent points are in the path
  int object = -1;  // index into Model::wrap_objects
  int segment = -1;
  // The wrap frame in the root frame: x_root = rotation * x_wrap + origin.
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  WrapSolution solution;  // from the last shape call, in the wrap frame
  Eigen::Vector3d p1 = Eigen::Vector3d::Zero();  // that call's end points, wrap frame
  Eigen::Vector3d p2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d root(const Eigen::Vector3d& x_wrap) const { return rotation * x_wrap + origin; }
};

// A point of the path as walked: a path point, or a tangent point of a wrap.
struct PathNode {
  int point = -1;  // index into Muscle::points, or -1 for a tangent point
  int wrap = -1;   // for a tangent point: index into Muscle::wraps
  bool second = false;  // r2 of its wrap (else r1)
  int segment = -1;     // what it moves with (a tangent point: its wrap object's segment)
  Eigen::Vector3d x = Eigen::Vector3d::Zero();  // root frame
};

struct WrappedPath {
  int wrap_count = 0;
  PathWrap wraps[kMaxPathWraps];
  // The path in order: entry >= 0 is an active point (index into Muscle::points),
  // entry < 0 is wrap -1 - entry, standing for its two tangent points.
  int entry_count = 0;
  int entries[kMaxPathEntries];
  int node_count = 0;
  PathNode nodes[kMaxPathNodes];
  int passes = 0;          // Gauss-Seidel passes over the wraps
  bool converged = true;   // false when the pass limit was reached first

  bool any_on() const {
    for (int w = 0; w < wrap_count; ++w) {
      if (wraps[w].on) return true;
    }
    return false;
  }
  // Whether nodes i and i + 1 are the two tangent points of one wrap (joined by
  // its arc, not a straight line).
  bool joined_by_arc(int i) const {
    return nodes[i].point < 0 && !nodes[i].second && nodes[i + 1].point < 0 &&
           nodes[i + 1].wrap == nodes[i].wrap;
  }
};

// Applies the muscle's wraps at the state's pose (after update_kinematics()). With
// `derivatives` false the touching wraps' dr1, dr2 and darc are left zero (a length
// needs none). Throws std::length_error for a muscle with more points or wraps than fit.
void solve_wrapped_path(const Model& model, int muscle, const State& state, WrappedPath& path,
                        bool derivatives = true);

// The path's length: straight lines between consecutive nodes, arcs between a
// wrap's tangent points.
double wrapped_path_length(const WrappedPath& path);

}  // namespace reconsim::wrap
