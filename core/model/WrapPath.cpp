#include "reconsim/model/WrapPath.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "reconsim/model/MusclePath.h"
#include "reconsim/model/wrap/WrappedPath.h"

namespace reconsim {

namespace wrap {

namespace {

// Gauss-Seidel over a path's wraps stops when no tangent point moves more than this
// in a pass (and no wrap changed its segment), or after kMaxPasses.
constexpr double kConverged = 1e-13;
constexpr int kMaxPasses = 50;

// A wrap object's rotation in its segment, kept per thread while its angles stay
// the same: three sines and cosines per wrap and pose are a tenth of a wrapped
// muscle's time. Grows once to the model's object count; nothing is allocated after.
const Eigen::Matrix3d& cached_rotation(const Model& model, int object) {
  struct Entry {
    const Model* model = nullptr;
    Eigen::Vector3d angles = Eigen::Vector3d::Zero();
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  };
  static thread_local std::vector<Entry> cache;
  if (cache.size() <= static_cast<std::size_t>(object)) {
    cache.resize(std::max<std::size_t>(model.wrap_objects.size(), object + 1));
  }
  Entry& e = cache[object];
  const Eigen::Vector3d& angles = model.wrap_objects[object].xyz_body_rotation;
  if (e.model != &model || e.angles != angles) {
    e.model = &model;
    e.angles = angles;
    e.rotation = wrap_rotation(model.wrap_objects[object]);
  }
  return e.rotation;
}

void remove_entry(WrappedPath& path, int at) {
  for (int i = at; i + 1 < path.entry_count; ++i) path.entries[i] = path.entries[i + 1];
  --path.entry_count;
}

void insert_entry(WrappedPath& path, int at, int entry) {
  for (int i = path.entry_count; i > at; --i) path.entries[i] = path.entries[i - 1];
  path.entries[at] = entry;
  ++path.entry_count;
}

// The root-frame position of entry `e`'s first (or last) node.
Eigen::Vector3d entry_point(const WrappedPath& path, const Eigen::Vector3d* point_x, int e,
                            bool last) {
  const int entry = path.entries[e];
  if (entry >= 0) return point_x[entry];
  const PathWrap& w = path.wraps[-1 - entry];
  return w.root(last ? w.solution.r2 : w.solution.r1);
}

}  // namespace

void solve_wrapped_path(const Model& model, int muscle, const State& state, WrappedPath& path,
                        bool derivatives) {
  const Muscle& m = model.muscles[muscle];
  const int n = static_cast<int>(m.wraps.size());
  const int point_count = static_cast<int>(m.points.size());
  if (n > kMaxPathWraps || point_count + n > kMaxPathEntries) {
    throw std::length_error("muscle " + m.name + ": more than " +
                            std::to_string(kMaxPathWraps) + " wraps or " +
                            std::to_string(kMaxPathEntries - n) +
                            " path points cannot be wrapped");
  }
  // The active points' root positions, by point index (inactive ones unused).
  Eigen::Vector3d point_x[kMaxPathEntries];
  path.entry_count = 0;
  for (int i = 0; i < point_count; ++i) {
    if (!is_point_active(m.points[i], state)) continue;
    point_x[i] = point_in_root(model, m.points[i], state);
    path.entries[path.entry_count++] = i;
  }
  path.wrap_count = n;
  for (int w = 0; w < n; ++w) {
    PathWrap& pw = path.wraps[w];
    pw.on = false;
    pw.object = m.wraps[w].object;
    const WrapObject& object = model.wrap_objects[pw.object];
    pw.segment = object.segment;
    const RigidTransform& frame = state.segment_to_root[object.segment];
    pw.rotation = frame.rotation * cached_rotation(model, pw.object);
    pw.origin = frame.apply(object.translation);
  }
  // OpenSim uses its construction as it is on a path with one wrap, and the adjusted
  // (here: exact geodesic) cylinder when several wraps may meet.
  const CylinderTangents tangents = n == 1 ? CylinderTangents::Construction
                                           : CylinderTangents::Geodesic;
  const int max_passes = n == 1 ? 1 : kMaxPasses;
  path.converged = n <= 1;
  path.passes = 0;
  for (int pass = 0; pass < max_passes; ++pass) {
    ++path.passes;
    bool changed = false;
    double moved = 0.0;
    for (int w = 0; w < n; ++w) {
      PathWrap& pw = path.wraps[w];
      const MuscleWrap& mw = m.wraps[w];
      const WrapObject& object = model.wrap_objects[pw.object];
      // Where it was, to see whether it moved; then out of the path.
      const bool was_on = pw.on;
      int was_after = -1;
      const Eigen::Vector3d old_r1 = pw.solution.r1, old_r2 = pw.solution.r2;
      for (int e = 0; e < path.entry_count; ++e) {
        if (path.entries[e] != -1 - w) continue;
        was_after = e > 0 ? path.entries[e - 1] : -1;
        remove_entry(path, e);
        break;
      }
      pw.on = false;
      if (object.active) {
        // The range: the first active point at or after `first`, the last at or
        // before `last` (1-based, counting inactive points; < 1 means the ends).
        const int start = mw.first >= 1 ? mw.first - 1 : 0;
        const int end = mw.last >= 1 ? mw.last - 1 : point_count - 1;
        int ea = -1, eb = -1;
        for (int e = 0; e < path.entry_count; ++e) {
          const int entry = path.entries[e];
          if (entry < 0) continue;
          if (ea < 0 && entry >= start) ea = e;
          if (entry <= end) eb = e;
        }
        int best = -1;
        double best_change = std::numeric_limits<double>::infinity();
        WrapSolution chosen;
        Eigen::Vector3d chosen_p1, chosen_p2;
        const Eigen::Matrix3d to_wrap = pw.rotation.transpose();
        for (int e = ea; ea >= 0 && e < eb; ++e) {
          const Eigen::Vector3d a = to_wrap * (entry_point(path, point_x, e, true) - pw.origin);
          const Eigen::Vector3d b =
              to_wrap * (entry_point(path, point_x, e + 1, false) - pw.origin);
          const WrapSolution s = wrap_segment_value(object, mw.method, a, b, tangents);
          if (s.code == WrapCode::Mandatory) {
            best = e;
            chosen = s, chosen_p1 = a, chosen_p2 = b;
            break;
          }
          if (s.code == WrapCode::Wrapped) {
            const double change = s.wrapped_length(a, b) - (a - b).norm();
            if (change < best_change) {
              best_change = change;
              best = e;
              chosen = s, chosen_p1 = a, chosen_p2 = b;
            }
          }
        }
        if (best >= 0) {
          pw.on = true;
          pw.solution = chosen;
          pw.p1 = chosen_p1;
          pw.p2 = chosen_p2;
          insert_entry(path, best + 1, -1 - w);
          if (!was_on || was_after != path.entries[best]) {
            changed = true;
          } else {
            moved = std::max({moved, (chosen.r1 - old_r1).norm(), (chosen.r2 - old_r2).norm()});
          }
        }
      }
      if (was_on && !pw.on) changed = true;
    }
    if (n > 1 && pass > 0 && !changed && moved < kConverged) {
      path.converged = true;
      break;
    }
  }

  // The derivatives only of what touches in the end (the same inputs give the same
  // values, bit for bit).
  for (int w = 0; derivatives && w < n; ++w) {
    PathWrap& pw = path.wraps[w];
    const WrapObject& object = model.wrap_objects[pw.object];
    if (pw.on && object.shape == WrapShape::Cylinder) {
      pw.solution = wrap_segment(object, m.wraps[w].method, pw.p1, pw.p2, tangents);
    }
  }

  path.node_count = 0;
  for (int e = 0; e < path.entry_count; ++e) {
    const int entry = path.entries[e];
    if (entry >= 0) {
      PathNode& node = path.nodes[path.node_count++];
      node = PathNode{};
      node.point = entry;
      node.segment = m.points[entry].segment;
      node.x = point_x[entry];
      continue;
    }
    const int w = -1 - entry;
    for (int k = 0; k < 2; ++k) {
      PathNode& node = path.nodes[path.node_count++];
      node = PathNode{};
      node.wrap = w;
      node.second = k == 1;
      node.segment = path.wraps[w].segment;
      node.x = path.wraps[w].root(k == 0 ? path.wraps[w].solution.r1 : path.wraps[w].solution.r2);
    }
  }
}

double wrapped_path_length(const WrappedPath& path) {
  double length = 0.0;
  for (int i = 0; i + 1 < path.node_count; ++i) {
    length += path.joined_by_arc(i) ? path.wraps[path.nodes[i].wrap].solution.arc
                                    : (path.nodes[i + 1].x - path.nodes[i].x).norm();
  }
  return length;
}

}  // namespace wrap

std::vector<WrapContact> wrap_contacts(const Model& model, int muscle, const State& state) {
  std::vector<WrapContact> out;
  if (model.muscles[muscle].wraps.empty()) return out;
  wrap::WrappedPath path;
  wrap::solve_wrapped_path(model, muscle, state, path, false);
  int after = -1;
  for (int e = 0; e < path.entry_count; ++e) {
    const int entry = path.entries[e];
    if (entry >= 0) {
      after = entry;
      continue;
    }
    const wrap::PathWrap& w = path.wraps[-1 - entry];
    WrapContact contact;
    contact.wrap = -1 - entry;
    contact.object = w.object;
    contact.after_point = after;
    contact.r1 = w.root(w.solution.r1);
    contact.r2 = w.root(w.solution.r2);
    contact.arc = w.solution.arc;
    out.push_back(contact);
  }
  return out;
}

void muscle_path_polyline(const Model& model, int muscle, const State& state,
                          std::vector<Eigen::Vector3d>& out, double spacing) {
  out.clear();
  const Muscle& m = model.muscles[muscle];
  if (m.wraps.empty()) {
    for (const PathPoint& point : m.points) {
      if (is_point_active(point, state)) out.push_back(point_in_root(model, point, state));
    }
    return;
  }
  wrap::WrappedPath path;
  wrap::solve_wrapped_path(model, muscle, state, path, false);
  if (!(spacing > 0)) spacing = 0.002;
  std::vector<Eigen::Vector3d> arc;
  for (int i = 0; i < path.node_count; ++i) {
    if (i + 1 < path.node_count && path.joined_by_arc(i)) {
      const wrap::PathWrap& w = path.wraps[path.nodes[i].wrap];
      const int count = std::max(2, static_cast<int>(std::ceil(w.solution.arc / spacing)) + 1);
      arc.resize(count);
      wrap::wrap_arc_points(model.wrap_objects[w.object], m.wraps[path.nodes[i].wrap].method,
                            w.p1, w.p2, w.solution, count, arc.data());
      for (const Eigen::Vector3d& x : arc) out.push_back(w.root(x));
      ++i;  // the arc ended on the second tangent point
      continue;
    }
    out.push_back(path.nodes[i].x);
  }
}

}  // namespace reconsim
