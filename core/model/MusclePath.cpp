#include "reconsim/model/MusclePath.h"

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

Eigen::Vector3d point_in_segment(const Model& model, const PathPoint& point, const State& state) {
  if (!point.is_moving()) return point.position;
  Eigen::Vector3d x = point.position;
  for (int axis = 0; axis < 3; ++axis) {
    if (const auto& motion = point.moving[axis]) {
      x[axis] = model.functions[motion->function].curve.value(state.q[motion->coordinate]);
    }
  }
  return x;
}

Eigen::Vector3d point_in_root(const Model& model, const PathPoint& point, const State& state) {
  return state.segment_to_root[point.segment].apply(point_in_segment(model, point, state));
}

double muscle_tendon_length(const Model& model, int muscle, const State& state) {
  double length = 0.0;
  bool have_previous = false;
  Eigen::Vector3d previous = Eigen::Vector3d::Zero();
  for (const PathPoint& point : model.muscles[muscle].points) {
    if (!is_point_active(point, state)) continue;
    const Eigen::Vector3d current = point_in_root(model, point, state);
    if (have_previous) length += (current - previous).norm();
    previous = current;
    have_previous = true;
  }
  return length;
}

bool muscle_depends_on(const Model& model, int muscle, int coordinate, const State& state) {
  const auto& points = model.muscles[muscle].points;
  if (points.empty()) return false;
  // The relative placement of any two points' segments is fixed by the joints on the
  // paths from the first point's segment to each of the others.
  std::uint64_t coordinates = 0;
  for (const PathPoint& point : points) {
    coordinates |= state.coordinates_between(points.front().segment, point.segment);
    for (const CoordinateRange& range : point.ranges) {
      if (range.coordinate == coordinate) return true;
    }
    for (const auto& motion : point.moving) {
      if (motion && motion->coordinate == coordinate) return true;
    }
  }
  return coordinate < 64 ? ((coordinates >> coordinate) & 1) != 0 : true;
}

namespace {

// Calls visit(unit direction from a to b, point a, segment a, point b, segment b,
// length, path point a, path point b) for each line of the path between
// consecutive active points.
template <class Visit>
void for_each_line(const Model& model, int muscle, const State& state, Visit visit) {
  const PathPoint* previous_point = nullptr;
  Eigen::Vector3d previous = Eigen::Vector3d::Zero();
  for (const PathPoint& point : model.muscles[muscle].points) {
    if (!is_point_active(point, state)) continue;
    const Eigen::Vector3d current = point_in_root(model, point, state);
    if (previous_point) {
      const Eigen::Vector3d line = current - previous;
      const double length = line.norm();
      // Coincident points have no direction and add nothing to the length's rate.
      if (length > 0) {
        visit(line / length, previous, previous_point->segment, current, point.segment, length,
              *previous_point, point);
      }
    }
    previous = current;
    previous_point = &point;
  }
}

// A moving point's own velocity in the root frame per unit rate of coordinate c
// (OpenSim's MovingPathPoint): the segment's rotation applied to df/dq along each
// axis that follows c. Zero for a fixed point.
Eigen::Vector3d own_velocity(const Model& model, const PathPoint& point, int c,
                             const State& state) {
  Eigen::Vector3d local = Eigen::Vector3d::Zero();
  for (int axis = 0; axis < 3; ++axis) {
    const auto& motion = point.moving[axis];
    if (motion && motion->coordinate == c) {
      local[axis] = model.functions[motion->function].curve.derivative(state.q[c]);
    }
  }
  return state.segment_to_root[point.segment].rotation * local;
}

// The part of a line's lengthening rate that comes from its moving ends.
double moving_ends_rate(const Model& model, const Eigen::Vector3d& u, const PathPoint& a,
                        const PathPoint& b, int c, const State& state) {
  double rate = 0.0;
  if (b.is_moving()) rate += u.dot(own_velocity(model, b, c, state));
  if (a.is_moving()) rate -= u.dot(own_velocity(model, a, c, state));
  return rate;
}

// The rate of change of a line's length per unit rate of coordinate c, from the
// twists of its end segments: u . (vb - va) with v = w x p + v0 at each end,
// written as w . (p x u) + u . v0 so that the two cross products are made once
// per line, not once per coordinate.
struct LineEnds {
  Eigen::Vector3d u, a_cross_u, b_cross_u;
  LineEnds(const Eigen::Vector3d& direction, const Eigen::Vector3d& a, const Eigen::Vector3d& b)
      : u(direction), a_cross_u(a.cross(direction)), b_cross_u(b.cross(direction)) {}
  double lengthening_rate(const Twist& ta, const Twist& tb) const {
    return tb.angular.dot(b_cross_u) - ta.angular.dot(a_cross_u) + u.dot(tb.linear - ta.linear);
  }
};

}  // namespace

double moment_arm(const Model& model, int muscle, int coordinate, const State& state) {
  double rate = 0.0;  // dL/dq
  for_each_line(model, muscle, state,
                [&](const Eigen::Vector3d& u, const Eigen::Vector3d& a, int sa,
                    const Eigen::Vector3d& b, int sb, double, const PathPoint& pa,
                    const PathPoint& pb) {
                  if (pa.is_moving() || pb.is_moving()) {
                    rate += moving_ends_rate(model, u, pa, pb, coordinate, state);
                  }
                  if (sa == sb) return;  // a line within one segment keeps its length
                  if (!((state.coordinates_between(sa, sb) >> coordinate) & 1)) return;
                  rate += LineEnds(u, a, b).lengthening_rate(state.twist(sa, coordinate),
                                                             state.twist(sb, coordinate));
                });
  return -rate;
}

double length_and_moment_arms(const Model& model, int muscle, const State& state, double* out) {
  const int n = static_cast<int>(state.q.size());
  for (int c = 0; c < n; ++c) out[c] = 0.0;
  double total = 0.0;
  for_each_line(
      model, muscle, state,
      [&](const Eigen::Vector3d& u, const Eigen::Vector3d& a, int sa, const Eigen::Vector3d& b,
          int sb, double length, const PathPoint& pa, const PathPoint& pb) {
        total += length;
        if (pa.is_moving() || pb.is_moving()) {
          for (int c = 0; c < n; ++c) out[c] -= moving_ends_rate(model, u, pa, pb, c, state);
        }
        if (sa == sb) return;
        // Only the joints between the two segments change this line's
        // length; the others move both ends together.
        std::uint64_t coordinates = state.coordinates_between(sa, sb);
        const LineEnds ends(u, a, b);
        for (int c = 0; c < n && coordinates; ++c, coordinates >>= 1) {
          if (!(coordinates & 1)) continue;
          out[c] -= ends.lengthening_rate(state.twist(sa, c), state.twist(sb, c));
        }
      });
  return total;
}

void moment_arms(const Model& model, int muscle, const State& state, double* out) {
  length_and_moment_arms(model, muscle, state, out);
}

}  // namespace reconsim
