#include "reconsim/geometry/MeshTopology.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdint>
#include <map>
#include <numeric>
#include <utility>
#include <vector>

namespace reconsim {

namespace {

int find_root(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

}  // namespace

std::string MeshTopology::summary() const {
  return std::to_string(triangles) + " triangles, " + std::to_string(boundary_edges) +
         " boundary edges, " + std::to_string(non_manifold_edges) + " non-manifold edges, " +
         std::to_string(misoriented_edges) + " misoriented edges, " +
         std::to_string(degenerate_triangles) + " degenerate triangles, " +
         std::to_string(components) + " components, Euler characteristic " +
         std::to_string(euler_characteristic) + ", volume " + std::to_string(volume) + " m^3";
}

MeshTopology analyze_topology(const BoneMesh& mesh, double min_area) {
  MeshTopology t;
  // Directed edge counts per undirected edge: (a<b) -> [count a->b, count b->a].
  std::map<std::pair<int, int>, std::pair<int, int>> edges;
  std::vector<int> parent(mesh.vertices.size());
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<bool> used(mesh.vertices.size(), false);
  for (const std::vector<int>& polygon : mesh.polygons) {
    if (polygon.size() == 3) {
      ++t.triangles;
    } else {
      ++t.non_triangles;
    }
    const Eigen::Vector3d& a = mesh.vertices[polygon[0]];
    for (std::size_t k = 1; k + 1 < polygon.size(); ++k) {
      const Eigen::Vector3d& b = mesh.vertices[polygon[k]];
      const Eigen::Vector3d& c = mesh.vertices[polygon[k + 1]];
      const Eigen::Vector3d cross = (b - a).cross(c - a);
      t.area += 0.5 * cross.norm();
      t.volume += a.dot(b.cross(c)) / 6.0;  // signed tetrahedron with the origin
      if (polygon.size() == 3 && 0.5 * cross.norm() < min_area) ++t.degenerate_triangles;
    }
    if (polygon.size() == 3 &&
        (polygon[0] == polygon[1] || polygon[1] == polygon[2] || polygon[0] == polygon[2])) {
      ++t.degenerate_triangles;
    }
    for (std::size_t k = 0; k < polygon.size(); ++k) {
      const int from = polygon[k];
      const int to = polygon[(k + 1) % polygon.size()];
      used[from] = true;
      if (from == to) continue;
      auto& count = edges[{std::min(from, to), std::max(from, to)}];
      (from < to ? count.first : count.second) += 1;
      parent[find_root(parent, from)] = find_root(parent, to);
    }
  }
  for (const auto& [edge, count] : edges) {
    const int total = count.first + count.second;
    if (total == 1) ++t.boundary_edges;
    if (total > 2) ++t.non_manifold_edges;
    if (total == 2 && count.first != 1) ++t.misoriented_edges;
  }
  std::size_t used_vertices = 0;
  for (std::size_t v = 0; v < used.size(); ++v) {
    if (!used[v]) {
      ++t.unused_vertices;
      continue;
    }
    ++used_vertices;
    if (find_root(parent, static_cast<int>(v)) == static_cast<int>(v)) ++t.components;
  }
  t.euler_characteristic = static_cast<long>(used_vertices) - static_cast<long>(edges.size()) +
                           static_cast<long>(mesh.polygons.size());
  return t;
}

}  // namespace reconsim
