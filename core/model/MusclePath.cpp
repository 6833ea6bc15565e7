#include "model/MusclePath.h"

namespace reconsim {

bool is_point_active(const PathPoint& point, const State& state) {
  for (const CoordinateRange& range : point.ranges) {
    const double q = state.q[range.coordinate];
    if (q < range.min || q > range.max) return false;
  }
  return true;
}

Eigen::Vector3d point_in_root(const PathPoint& point, const State& state) {
  return state.segment_to_root[point.segment].apply(point.position);
}

double muscle_tendon_length(const Model& model, int muscle, const State& state) {
  double length = 0.0;
  bool have_previous = false;
  Eigen::Vector3d previous;
  for (const PathPoint& point : model.muscles[muscle].points) {
    if (!is_point_active(point, state)) continue;
    const Eigen::Vector3d current = point_in_root(point, state);
    if (have_previous) length += (current - previous).norm();
    previous = current;
    have_previous = true;
  }
  return length;
}

}  // namespace reconsim
