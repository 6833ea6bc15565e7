// The polygon mesh of one bone surface, in the reference frame of its body segment (Delp 1990,
// Appendix C). Polygons may have any number (>= 3) of vertices, as SIMM's bone files allow.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

namespace reconsim {

struct BoneMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<Eigen::Vector3d> normals;    // empty, or one per vertex
  std::vector<std::vector<int>> polygons;  // 0-based indices into vertices

  bool operator==(const BoneMesh& other) const {
    return vertices == other.vertices && normals == other.normals && polygons == other.polygons;
  }
  bool operator!=(const BoneMesh& other) const { return !(*this == other); }
};

// Scales a mesh's vertices along x, y and z (a bone's scale factors). Normals follow
// as normals do (by the inverse scale, renormalised), and a scale that mirrors (an
// odd number of negative factors) reverses each polygon so its outside stays outside.
inline void scale_bone_mesh(BoneMesh& mesh, const Eigen::Vector3d& scale) {
  if (scale == Eigen::Vector3d::Ones()) return;
  for (Eigen::Vector3d& v : mesh.vertices) v = v.cwiseProduct(scale);
  for (Eigen::Vector3d& n : mesh.normals) {
    const Eigen::Vector3d m = n.cwiseQuotient(scale);
    const double length = m.norm();
    n = length > 0 && std::isfinite(length) ? Eigen::Vector3d(m / length) : n;
  }
  if (scale.x() * scale.y() * scale.z() < 0) {
    for (std::vector<int>& polygon : mesh.polygons) std::reverse(polygon.begin(), polygon.end());
  }
}

}  // namespace reconsim
