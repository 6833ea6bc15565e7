#include "reconsim/model/MusclePath.h"

#include <algorithm>
#include <optional>

#include "reconsim/model/wrap/WrappedPath.h"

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
  if (!model.muscles[muscle].wraps.empty()) {
    // One per thread, reused: a WrappedPath is a few kilobytes that need no clearing.
    static thread_local wrap::WrappedPath path;
    wrap::solve_wrapped_path(model, muscle, state, path, false);
    return wrap::wrapped_path_length(path);
  }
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


// The coordinates that can change a wrapped path's length: those of the joints
// between its first node's segment and every other node's (a wrap's tangent points
// move with its object's segment), and those that move its moving points. The
// others leave every node fixed relative to the first, so their moment arms are
// exactly zero.
std::uint64_t wrapped_path_coordinates(const Model& model, const Muscle& muscle,
                                       const wrap::WrappedPath& path, const State& state) {
  if (state.joints_to_root.empty() || state.q.size() > 64) return ~std::uint64_t{0};
  std::uint64_t coordinates = 0;
  const int reference = path.nodes[0].segment;
  for (int i = 1; i < path.node_count; ++i) {
    coordinates |= state.coordinates_between(reference, path.nodes[i].segment);
  }
  for (int i = 0; i < path.node_count; ++i) {
    if (path.nodes[i].point < 0) continue;
    for (const auto& motion : muscle.points[path.nodes[i].point].moving) {
      if (motion) coordinates |= std::uint64_t{1} << motion->coordinate;
    }
  }
  (void)model;
  return coordinates;
}

// dL/dq_c of a wrapped path, exactly: each node's velocity per unit rate of c (a
// path point's from its segment's twist and its own motion; a tangent point's from
// its wrap frame's twist plus the shape's derivatives applied to its two end
// points' velocities relative to that frame), then the straight lines' rates and
// the arcs'. Where wraps meet, a tangent point's velocity depends on another's:
// the same Gauss-Seidel order as the path's, repeated until it settles.
double wrapped_path_rate(const Model& model, const Muscle& muscle, const wrap::WrappedPath& path,
                         int c, const State& state) {
  Eigen::Vector3d velocity[wrap::kMaxPathNodes];
  int first_node[wrap::kMaxPathWraps];
  int on_count = 0;
  for (int w = 0; w < path.wrap_count; ++w) first_node[w] = -1;
  for (int i = 0; i < path.node_count; ++i) {
    const wrap::PathNode& node = path.nodes[i];
    velocity[i] = state.twist(node.segment, c).velocity_of(node.x);
    if (node.point >= 0) {
      const PathPoint& point = muscle.points[node.point];
      if (point.is_moving()) velocity[i] += own_velocity(model, point, c, state);
    } else if (!node.second) {
      first_node[node.wrap] = i;
      ++on_count;
    }
  }
  double arc_rate[wrap::kMaxPathWraps] = {};
  const int sweeps = on_count <= 1 ? 1 : 100;
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    double change = 0.0;
    for (int w = 0; w < path.wrap_count; ++w) {
      const int i = first_node[w];
      if (i < 0) continue;
      const wrap::PathWrap& pw = path.wraps[w];
      const Twist& frame = state.twist(pw.segment, c);
      const Eigen::Matrix3d to_wrap = pw.rotation.transpose();
      const wrap::PathNode& a = path.nodes[i - 1];
      const wrap::PathNode& b = path.nodes[i + 2];
      Eigen::Matrix<double, 6, 1> ends;
      ends.head<3>() = to_wrap * (velocity[i - 1] - frame.velocity_of(a.x));
      ends.tail<3>() = to_wrap * (velocity[i + 2] - frame.velocity_of(b.x));
      const Eigen::Vector3d v1 =
          frame.velocity_of(path.nodes[i].x) + pw.rotation * (pw.solution.dr1 * ends);
      const Eigen::Vector3d v2 =
          frame.velocity_of(path.nodes[i + 1].x) + pw.rotation * (pw.solution.dr2 * ends);
      if (sweeps > 1) {
        change = std::max({change, (v1 - velocity[i]).cwiseAbs().maxCoeff(),
                           (v2 - velocity[i + 1]).cwiseAbs().maxCoeff()});
      }
      velocity[i] = v1;
      velocity[i + 1] = v2;
      arc_rate[w] = (pw.solution.darc * ends)(0, 0);
    }
    if (sweep > 0 && change < 1e-15) break;
  }
  double rate = 0.0;
  for (int i = 0; i + 1 < path.node_count; ++i) {
    if (path.joined_by_arc(i)) {
      rate += arc_rate[path.nodes[i].wrap];
      continue;
    }
    const Eigen::Vector3d line = path.nodes[i + 1].x - path.nodes[i].x;
    const double length = line.norm();
    if (length > 0) rate += line.dot(velocity[i + 1] - velocity[i]) / length;
  }
  return rate;
}

// One touching wrap (the common case) the cheap way: its length L_w(A, B) between
// its two end points A and B (path points) has the gradient g_A, g_B (root frame,
// from the shape's exact derivatives), so that per coordinate its rate is
// g_A . (v_A - v_frame(A)) + g_B . (v_B - v_frame(B)), the frame being the wrap
// object's segment, written with the cross products made once (as LineEnds).
struct SingleWrapRates {
  int a = -1, b = -1;  // the end nodes
  int segment_a = -1, segment_b = -1, segment_wrap = -1;
  Eigen::Vector3d ga, gb, a_cross_ga, b_cross_gb;
  SingleWrapRates(const wrap::WrappedPath& path, int first_tangent) {
    const wrap::PathWrap& w = path.wraps[path.nodes[first_tangent].wrap];
    const wrap::WrapSolution& s = w.solution;
    Eigen::Vector3d u1 = w.p1 - s.r1, u2 = s.r2 - w.p2;
    const double n1 = u1.norm(), n2 = u2.norm();
    u1 = n1 > 0 ? Eigen::Vector3d(u1 / n1) : Eigen::Vector3d::Zero();
    u2 = n2 > 0 ? Eigen::Vector3d(u2 / n2) : Eigen::Vector3d::Zero();
    Eigen::Matrix<double, 1, 6> g = -u1.transpose() * s.dr1 + u2.transpose() * s.dr2 + s.darc;
    g.head<3>() += u1.transpose();
    g.tail<3>() -= u2.transpose();
    ga = w.rotation * g.head<3>().transpose();
    gb = w.rotation * g.tail<3>().transpose();
    a = first_tangent - 1;
    b = first_tangent + 2;
    segment_a = path.nodes[a].segment;
    segment_b = path.nodes[b].segment;
    segment_wrap = w.segment;
    a_cross_ga = path.nodes[a].x.cross(ga);
    b_cross_gb = path.nodes[b].x.cross(gb);
  }
  double rate(const Twist& ta, const Twist& tb, const Twist& tw) const {
    return ta.angular.dot(a_cross_ga) + ta.linear.dot(ga) + tb.angular.dot(b_cross_gb) +
           tb.linear.dot(gb) - tw.angular.dot(a_cross_ga + b_cross_gb) -
           tw.linear.dot(ga + gb);
  }
};

// The length's rate for a path with one touching wrap: the straight lines between
// path points as the straight path has them, and the wrap's term.
double single_wrap_rate(const Model& model, const Muscle& muscle, const wrap::WrappedPath& path,
                        const SingleWrapRates& wrap, int c, const State& state) {
  double rate = 0.0;
  for (int i = 0; i + 1 < path.node_count; ++i) {
    const wrap::PathNode& na = path.nodes[i];
    const wrap::PathNode& nb = path.nodes[i + 1];
    if (na.point < 0 || nb.point < 0) continue;  // the wrap's own lines are in its term
    const Eigen::Vector3d line = nb.x - na.x;
    const double length = line.norm();
    if (!(length > 0)) continue;
    const Eigen::Vector3d u = line / length;
    const PathPoint& pa = muscle.points[na.point];
    const PathPoint& pb = muscle.points[nb.point];
    if (pa.is_moving() || pb.is_moving()) rate += moving_ends_rate(model, u, pa, pb, c, state);
    if (na.segment == nb.segment) continue;
    if (!((state.coordinates_between(na.segment, nb.segment) >> c) & 1)) continue;
    rate += LineEnds(u, na.x, nb.x).lengthening_rate(state.twist(na.segment, c),
                                                      state.twist(nb.segment, c));
  }
  const PathPoint& pa = muscle.points[path.nodes[wrap.a].point];
  const PathPoint& pb = muscle.points[path.nodes[wrap.b].point];
  if (pa.is_moving()) rate += wrap.ga.dot(own_velocity(model, pa, c, state));
  if (pb.is_moving()) rate += wrap.gb.dot(own_velocity(model, pb, c, state));
  rate += wrap.rate(state.twist(wrap.segment_a, c), state.twist(wrap.segment_b, c),
                    state.twist(wrap.segment_wrap, c));
  return rate;
}

// The wrapped path's length and, for the coordinates in `wanted` (bit c), its
// moment arms into out[c]; false (and nothing written) when no wrap touches, so
// that the caller takes the straight path's faster route.
bool wrapped_length_and_moment_arms(const Model& model, int muscle, const State& state,
                                    std::uint64_t wanted, int only, double& length,
                                    double* out) {
  const Muscle& m = model.muscles[muscle];
  static thread_local wrap::WrappedPath path;  // reused, as in muscle_tendon_length
  wrap::solve_wrapped_path(model, muscle, state, path);
  if (!path.any_on()) return false;
  length = wrap::wrapped_path_length(path);
  const int n = static_cast<int>(state.q.size());
  const std::uint64_t crossed = wrapped_path_coordinates(model, m, path, state);
  int touching = 0, first_tangent = -1;
  for (int i = 0; i < path.node_count; ++i) {
    if (path.nodes[i].point >= 0 || path.nodes[i].second) continue;
    ++touching;
    first_tangent = i;
  }
  std::optional<SingleWrapRates> single;
  if (touching == 1) single.emplace(path, first_tangent);
  for (int c = 0; c < n; ++c) {
    if (only >= 0 && c != only) continue;
    const bool in = c < 64 ? ((crossed >> c) & 1) != 0 : crossed == ~std::uint64_t{0};
    const bool asked = only >= 0 || (c < 64 ? ((wanted >> c) & 1) != 0 : true);
    if (!asked) continue;
    double rate = 0.0;
    if (in) {
      rate = single ? single_wrap_rate(model, m, path, *single, c, state)
                    : wrapped_path_rate(model, m, path, c, state);
    }
    out[only >= 0 ? 0 : c] = -rate;
  }
  return true;
}

}  // namespace

double moment_arm(const Model& model, int muscle, int coordinate, const State& state) {
  if (!model.muscles[muscle].wraps.empty()) {
    double length = 0.0, arm = 0.0;
    if (wrapped_length_and_moment_arms(model, muscle, state, 0, coordinate, length, &arm)) {
      return arm;
    }
  }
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
  if (!model.muscles[muscle].wraps.empty() &&
      wrapped_length_and_moment_arms(model, muscle, state, ~std::uint64_t{0}, -1, total, out)) {
    return total;
  }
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
