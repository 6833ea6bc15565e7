#include "reconsim/model/MeshFacts.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <unordered_map>
#include <utility>
#include <vector>

namespace reconsim {

namespace {

void check_polygons(const BoneMesh& mesh) {
  const int vertex_count = static_cast<int>(mesh.vertices.size());
  for (int v = 0; v < vertex_count; ++v) {
    if (!mesh.vertices[v].allFinite()) {
      throw std::invalid_argument("mesh vertex " + std::to_string(v) + " is not finite");
    }
  }
  for (std::size_t p = 0; p < mesh.polygons.size(); ++p) {
    const std::vector<int>& polygon = mesh.polygons[p];
    if (polygon.size() < 3) {
      throw std::invalid_argument("mesh polygon " + std::to_string(p) + " has " +
                                  std::to_string(polygon.size()) +
                                  " vertices (a polygon needs at least 3)");
    }
    for (int index : polygon) {
      if (index < 0 || index >= vertex_count) {
        throw std::invalid_argument("mesh polygon " + std::to_string(p) + " uses vertex " +
                                    std::to_string(index) + ", but the mesh has " +
                                    std::to_string(vertex_count) + " vertices");
      }
    }
  }
}

// A directed edge a -> b as one key (indices are non-negative ints).
std::uint64_t edge_key(int a, int b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
         static_cast<std::uint32_t>(b);
}

std::string edge_name(int a, int b) {
  return "edge (" + std::to_string(a) + ", " + std::to_string(b) + ")";
}

// For each undirected edge (smaller index first), the polygons containing it, in order.
std::unordered_map<std::uint64_t, std::vector<int>> polygons_by_edge(const BoneMesh& mesh) {
  std::unordered_map<std::uint64_t, std::vector<int>> edges;
  edges.reserve(mesh.polygons.size() * 2);
  for (std::size_t p = 0; p < mesh.polygons.size(); ++p) {
    const std::vector<int>& polygon = mesh.polygons[p];
    for (std::size_t k = 0; k < polygon.size(); ++k) {
      const int a = polygon[k];
      const int b = polygon[(k + 1) % polygon.size()];
      edges[edge_key(std::min(a, b), std::max(a, b))].push_back(static_cast<int>(p));
    }
  }
  return edges;
}

std::string polygon_list(const std::vector<int>& polygons) {
  std::string text = std::to_string(polygons.size()) +
                     (polygons.size() == 1 ? " polygon (polygon " : " polygons (polygons ");
  for (std::size_t k = 0; k < polygons.size(); ++k) {
    if (k > 0) text += ", ";
    text += std::to_string(polygons[k]);
  }
  return text + ")";
}

// The first edge, in polygon order, that is not in exactly two polygons.
std::optional<std::string> first_unshared_edge(
    const BoneMesh& mesh, const std::unordered_map<std::uint64_t, std::vector<int>>& edges) {
  for (const std::vector<int>& polygon : mesh.polygons) {
    for (std::size_t k = 0; k < polygon.size(); ++k) {
      const int a = std::min(polygon[k], polygon[(k + 1) % polygon.size()]);
      const int b = std::max(polygon[k], polygon[(k + 1) % polygon.size()]);
      const std::vector<int>& sharing = edges.at(edge_key(a, b));
      if (sharing.size() == 1) {
        return edge_name(a, b) + " is in " + polygon_list(sharing) + ": the surface is open there";
      }
      if (sharing.size() > 2) {
        return edge_name(a, b) + " is in " + polygon_list(sharing) +
               ": more than two faces meet there (not a manifold)";
      }
    }
  }
  return std::nullopt;
}

}  // namespace

double enclosed_volume(const BoneMesh& mesh) {
  check_polygons(mesh);
  if (mesh.polygons.empty()) return 0.0;
  // Each triangle adds the signed volume of its tetrahedron with a reference point; for a
  // closed surface the sum does not depend on that point, and one near the mesh keeps the
  // triple products small (a bone far from its segment's origin loses no digits).
  Eigen::Vector3d reference = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& vertex : mesh.vertices) reference += vertex;
  reference /= static_cast<double>(mesh.vertices.size());
  double six_volume = 0.0;
  for (const std::vector<int>& polygon : mesh.polygons) {
    const Eigen::Vector3d a = mesh.vertices[polygon[0]] - reference;
    for (std::size_t k = 1; k + 1 < polygon.size(); ++k) {
      const Eigen::Vector3d b = mesh.vertices[polygon[k]] - reference;
      const Eigen::Vector3d c = mesh.vertices[polygon[k + 1]] - reference;
      six_volume += a.dot(b.cross(c));
    }
  }
  return six_volume / 6.0;
}

std::optional<std::string> find_open_edge(const BoneMesh& mesh) {
  check_polygons(mesh);
  if (mesh.polygons.empty()) return std::string("the mesh has no polygons");
  return first_unshared_edge(mesh, polygons_by_edge(mesh));
}

std::optional<std::string> find_manifold_problem(const BoneMesh& mesh) {
  check_polygons(mesh);
  if (mesh.polygons.empty()) return std::string("the mesh has no polygons");

  for (std::size_t p = 0; p < mesh.polygons.size(); ++p) {
    std::vector<int> sorted = mesh.polygons[p];
    std::sort(sorted.begin(), sorted.end());
    const auto repeated = std::adjacent_find(sorted.begin(), sorted.end());
    if (repeated != sorted.end()) {
      return "polygon " + std::to_string(p) + " uses vertex " + std::to_string(*repeated) +
             " more than once";
    }
  }

  const auto edges = polygons_by_edge(mesh);
  if (auto problem = first_unshared_edge(mesh, edges)) return problem;

  // Every edge is in two polygons: they must run along it in opposite directions.
  std::unordered_map<std::uint64_t, int> directed;  // directed edge -> first polygon using it
  directed.reserve(edges.size() * 2);
  for (std::size_t p = 0; p < mesh.polygons.size(); ++p) {
    const std::vector<int>& polygon = mesh.polygons[p];
    for (std::size_t k = 0; k < polygon.size(); ++k) {
      const int a = polygon[k];
      const int b = polygon[(k + 1) % polygon.size()];
      const auto [it, inserted] = directed.emplace(edge_key(a, b), static_cast<int>(p));
      if (!inserted) {
        return edge_name(a, b) + " runs the same way in polygons " + std::to_string(it->second) +
               " and " + std::to_string(p) +
               ": their orientations disagree (one of them faces inward)";
      }
    }
  }

  // Around a vertex v each polygon (..., prev, v, next, ...) leads from its edge (v, next)
  // to its edge (v, prev), which the neighbouring polygon has as its (v, next): following
  // next -> prev walks the fan. With the edges above this is a permutation of v's
  // neighbours; a single cycle through all of v's polygons is a disk, more are cones that
  // touch only at v.
  std::vector<std::vector<std::pair<int, int>>> fans(mesh.vertices.size());
  for (const std::vector<int>& polygon : mesh.polygons) {
    const std::size_t n = polygon.size();
    for (std::size_t k = 0; k < n; ++k) {
      fans[polygon[k]].emplace_back(polygon[(k + 1) % n], polygon[(k + n - 1) % n]);
    }
  }
  for (std::size_t v = 0; v < fans.size(); ++v) {
    std::vector<std::pair<int, int>>& fan = fans[v];
    if (fan.empty()) continue;
    std::sort(fan.begin(), fan.end());
    std::size_t walked = 0;
    int at = fan.front().first;
    do {
      const auto step = std::lower_bound(fan.begin(), fan.end(),
                                         std::make_pair(at, std::numeric_limits<int>::min()));
      // Always found: each neighbour is one polygon's next by the edge checks above.
      if (step == fan.end() || step->first != at) break;
      at = step->second;
      ++walked;
    } while (at != fan.front().first && walked <= fan.size());
    if (walked != fan.size()) {
      return "vertex " + std::to_string(v) + " joins " + std::to_string(fan.size()) +
             " polygons that form more than one fan around it (surfaces touching at a point)";
    }
  }
  return std::nullopt;
}

}  // namespace reconsim
