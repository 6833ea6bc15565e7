#include "reconsim/model/MeshClosestPoint.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace reconsim {

namespace {

constexpr int kLeafSize = 4;

Eigen::Vector3d closest_point_on_segment(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                         const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double length2 = ab.squaredNorm();
  if (!(length2 > 0.0)) return a;
  const double t = std::clamp((p - a).dot(ab) / length2, 0.0, 1.0);
  return a + t * ab;
}

// A triangle whose vertices are (nearly) collinear or equal: the closest of its edges'.
Eigen::Vector3d closest_point_on_edges(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  Eigen::Vector3d best = closest_point_on_segment(p, a, b);
  double best2 = (p - best).squaredNorm();
  for (const Eigen::Vector3d& q :
       {closest_point_on_segment(p, b, c), closest_point_on_segment(p, c, a)}) {
    const double d2 = (p - q).squaredNorm();
    if (d2 < best2) {
      best = q;
      best2 = d2;
    }
  }
  return best;
}

double box_distance2(const Eigen::Vector3d& p, const Eigen::Vector3d& min,
                     const Eigen::Vector3d& max) {
  double d2 = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double outside = std::max({min[k] - p[k], 0.0, p[k] - max[k]});
    d2 += outside * outside;
  }
  return d2;
}

}  // namespace

Eigen::Vector3d closest_point_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                          const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a;
  const Eigen::Vector3d ac = c - a;
  // |ab x ac| = |ab| |ac| sin(angle): below 1e-12 relative the barycentric
  // division below loses its digits, and the triangle is a segment anyway.
  if (!(ab.cross(ac).squaredNorm() > 1e-24 * ab.squaredNorm() * ac.squaredNorm())) {
    return closest_point_on_edges(p, a, b, c);
  }
  // Ericson 5.1.5: which Voronoi region of the triangle p is in.
  const Eigen::Vector3d ap = p - a;
  const double d1 = ab.dot(ap);
  const double d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;

  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp);
  const double d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;

  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + (d1 / (d1 - d3)) * ab;

  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp);
  const double d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;

  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + (d2 / (d2 - d6)) * ac;

  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0) {
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  }
  const double sum = va + vb + vc;
  if (!(sum > 0.0)) return closest_point_on_edges(p, a, b, c);  // rounding on a sliver
  return a + ab * (vb / sum) + ac * (vc / sum);
}

MeshClosestPoint::MeshClosestPoint(const BoneMesh& mesh)
    : MeshClosestPoint(std::vector<BoneMesh>{mesh}) {}

MeshClosestPoint::MeshClosestPoint(const std::vector<BoneMesh>& meshes) {
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    const BoneMesh& mesh = meshes[m];
    const int vertex_count = static_cast<int>(mesh.vertices.size());
    for (std::size_t p = 0; p < mesh.polygons.size(); ++p) {
      const std::vector<int>& polygon = mesh.polygons[p];
      const std::string where =
          "polygon " + std::to_string(p + 1) + " of mesh " + std::to_string(m + 1);
      if (polygon.size() < 3) throw std::invalid_argument(where + " has fewer than 3 vertices");
      for (int v : polygon) {
        if (v < 0 || v >= vertex_count) {
          throw std::invalid_argument(where + " uses vertex " + std::to_string(v + 1) + " of " +
                                      std::to_string(vertex_count));
        }
        if (!mesh.vertices[v].allFinite()) {
          throw std::invalid_argument(where + " has a vertex that is not a finite point");
        }
      }
      for (std::size_t k = 1; k + 1 < polygon.size(); ++k) {
        triangles_.push_back({mesh.vertices[polygon[0]], mesh.vertices[polygon[k]],
                              mesh.vertices[polygon[k + 1]], static_cast<int>(m),
                              static_cast<int>(p)});
      }
    }
  }
  if (triangles_.empty()) {
    throw std::invalid_argument(meshes.empty() ? "no bone mesh to find a closest point on"
                                               : "the bone mesh has no polygons");
  }
  build();
}

void MeshClosestPoint::build() {
  const int n = triangle_count();
  std::vector<Eigen::Vector3d> centroids(n);
  double scale = 0.0;
  for (int t = 0; t < n; ++t) {
    const Triangle& tri = triangles_[t];
    centroids[t] = (tri.a + tri.b + tri.c) / 3.0;
    scale = std::max({scale, tri.a.cwiseAbs().maxCoeff(), tri.b.cwiseAbs().maxCoeff(),
                      tri.c.cwiseAbs().maxCoeff()});
  }
  // A closest point computed on a triangle may lie a few rounding errors outside
  // the triangle's exact box; padded boxes never prune a triangle that could win.
  padding_ = 1e-12 * scale;
  order_.resize(n);
  for (int t = 0; t < n; ++t) order_[t] = t;
  nodes_.reserve(2 * (n / kLeafSize + 1));
  build_node(0, n, centroids, 0);
}

int MeshClosestPoint::build_node(int first, int count,
                                 const std::vector<Eigen::Vector3d>& centroids, int depth) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.push_back({});
  Eigen::Vector3d min = Eigen::Vector3d::Constant(HUGE_VAL);
  Eigen::Vector3d max = Eigen::Vector3d::Constant(-HUGE_VAL);
  Eigen::Vector3d cmin = min;
  Eigen::Vector3d cmax = max;
  for (int i = first; i < first + count; ++i) {
    const Triangle& tri = triangles_[order_[i]];
    min = min.cwiseMin(tri.a).cwiseMin(tri.b).cwiseMin(tri.c);
    max = max.cwiseMax(tri.a).cwiseMax(tri.b).cwiseMax(tri.c);
    cmin = cmin.cwiseMin(centroids[order_[i]]);
    cmax = cmax.cwiseMax(centroids[order_[i]]);
  }
  Node node;
  node.min = min.array() - padding_;
  node.max = max.array() + padding_;
  if (count <= kLeafSize || depth >= 60) {
    node.first = first;
    node.count = count;
    nodes_[index] = node;
    return index;
  }
  // Split at the median centroid along the longest extent: a balanced tree.
  int axis = 0;
  (cmax - cmin).maxCoeff(&axis);
  const int half = count / 2;
  std::nth_element(order_.begin() + first, order_.begin() + first + half,
                   order_.begin() + first + count, [&](int l, int r) {
                     if (centroids[l][axis] != centroids[r][axis]) {
                       return centroids[l][axis] < centroids[r][axis];
                     }
                     return l < r;
                   });
  node.left = build_node(first, half, centroids, depth + 1);
  node.right = build_node(first + half, count - half, centroids, depth + 1);
  nodes_[index] = node;
  return index;
}

SurfacePoint MeshClosestPoint::closest(const Eigen::Vector3d& query) const {
  if (!query.allFinite()) throw std::invalid_argument("the query point is not a finite point");
  struct Entry {
    int node;
    double distance2;  // to the node's box
  };
  Entry stack[128];  // depth <= 60 and each level leaves at most one sibling behind
  int top = 0;
  stack[top++] = {0, box_distance2(query, nodes_[0].min, nodes_[0].max)};
  double best2 = HUGE_VAL;
  int best = -1;
  Eigen::Vector3d best_point = Eigen::Vector3d::Zero();
  while (top > 0) {
    const Entry entry = stack[--top];
    if (entry.distance2 > best2) continue;  // not >=: an equally close triangle may win a tie
    const Node& node = nodes_[entry.node];
    if (node.count > 0) {
      for (int i = node.first; i < node.first + node.count; ++i) {
        const int t = order_[i];
        const Triangle& tri = triangles_[t];
        const Eigen::Vector3d q = closest_point_on_triangle(query, tri.a, tri.b, tri.c);
        const double d2 = (query - q).squaredNorm();
        if (d2 < best2 || (d2 == best2 && t < best)) {
          best2 = d2;
          best = t;
          best_point = q;
        }
      }
      continue;
    }
    const Entry left{node.left, box_distance2(query, nodes_[node.left].min, nodes_[node.left].max)};
    const Entry right{node.right,
                      box_distance2(query, nodes_[node.right].min, nodes_[node.right].max)};
    // The nearer child on top, so it is searched first and prunes the other.
    if (left.distance2 <= right.distance2) {
      stack[top++] = right;
      stack[top++] = left;
    } else {
      stack[top++] = left;
      stack[top++] = right;
    }
  }
  SurfacePoint result;
  result.point = best_point;
  result.distance = std::sqrt(best2);
  result.triangle = best;
  result.mesh = triangles_[best].mesh;
  result.polygon = triangles_[best].polygon;
  return result;
}

SurfacePoint closest_point_on_meshes(const std::vector<BoneMesh>& meshes,
                                     const Eigen::Vector3d& query) {
  return MeshClosestPoint(meshes).closest(query);
}

}  // namespace reconsim
