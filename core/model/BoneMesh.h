// The polygon mesh of one bone surface, in the reference frame of its body segment (Delp 1990,
// Appendix C). Polygons may have any number (>= 3) of vertices, as SIMM's bone files allow.
#pragma once

#include <Eigen/Core>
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

}  // namespace reconsim
