// Measures of closed triangle meshes used by the geometry tests: bounding boxes, solid
// centroids, distances from points to the surface, and whether a point is inside.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "reconsim/model/BoneMesh.h"

namespace reconsim::test {

struct Box {
  Eigen::Vector3d low = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d high = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());
  Eigen::Vector3d size() const { return high - low; }
  double volume() const { return size().cwiseMax(0.0).prod(); }
};

inline Box bounding_box(const BoneMesh& mesh) {
  Box box;
  for (const Eigen::Vector3d& v : mesh.vertices) {
    box.low = box.low.cwiseMin(v);
    box.high = box.high.cwiseMax(v);
  }
  return box;
}

// Volume of the intersection of two boxes over the volume of their union (1 when equal).
inline double box_overlap(const Box& a, const Box& b) {
  Box meet{a.low.cwiseMax(b.low), a.high.cwiseMin(b.high)};
  const double shared = meet.volume();
  return shared / (a.volume() + b.volume() - shared);
}

// Fans every polygon into triangles (OpenSim's meshes have quads).
inline std::vector<Eigen::Vector3i> triangles_of(const BoneMesh& mesh) {
  std::vector<Eigen::Vector3i> out;
  for (const std::vector<int>& p : mesh.polygons) {
    for (std::size_t k = 1; k + 1 < p.size(); ++k) out.emplace_back(p[0], p[k], p[k + 1]);
  }
  return out;
}

// The centroid of the solid a closed mesh bounds (of its vertices when it encloses no volume).
inline Eigen::Vector3d solid_centroid(const BoneMesh& mesh) {
  double volume = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3i& t : triangles_of(mesh)) {
    const Eigen::Vector3d& a = mesh.vertices[t[0]];
    const Eigen::Vector3d& b = mesh.vertices[t[1]];
    const Eigen::Vector3d& c = mesh.vertices[t[2]];
    const double v = a.dot(b.cross(c)) / 6.0;
    volume += v;
    moment += v * (a + b + c) / 4.0;
  }
  if (std::abs(volume) > 1e-12) return moment / volume;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& v : mesh.vertices) sum += v;
  return sum / static_cast<double>(mesh.vertices.size());
}

// Closest point on a triangle (Ericson, Real-Time Collision Detection, 5.1.5).
inline Eigen::Vector3d closest_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                           const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  }
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

inline double distance_to_surface(const BoneMesh& mesh, const Eigen::Vector3d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3i& t : triangles_of(mesh)) {
    const Eigen::Vector3d q =
        closest_on_triangle(p, mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]);
    best = std::min(best, (q - p).norm());
  }
  return best;
}

// The generalized winding number (sum of solid angles / 4 pi): 1 inside a closed, outward
// oriented mesh, 0 outside.
inline double winding_number(const BoneMesh& mesh, const Eigen::Vector3d& p) {
  double total = 0.0;
  for (const Eigen::Vector3i& t : triangles_of(mesh)) {
    const Eigen::Vector3d a = mesh.vertices[t[0]] - p;
    const Eigen::Vector3d b = mesh.vertices[t[1]] - p;
    const Eigen::Vector3d c = mesh.vertices[t[2]] - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double numerator = a.dot(b.cross(c));
    const double denominator = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    total += 2.0 * std::atan2(numerator, denominator);
  }
  return total / (4.0 * M_PI);
}

inline bool is_inside(const BoneMesh& mesh, const Eigen::Vector3d& p) {
  return winding_number(mesh, p) > 0.5;
}

// Distance from a point to a solid: 0 inside, else to its surface.
inline double distance_to_solid(const BoneMesh& mesh, const Eigen::Vector3d& p) {
  return is_inside(mesh, p) ? 0.0 : distance_to_surface(mesh, p);
}

}  // namespace reconsim::test
