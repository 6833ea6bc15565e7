// The closest point on a bone surface to a point in space: what the muscle editor's
// "attach to bone" (Delp 1990, section 3.3) needs to put a path point on the bone.
//
// The surface is the meshes' polygons, each fan-triangulated from its first vertex
// (exact for a convex planar polygon, as SIMM's are). The closest point on each
// triangle is found exactly as in Ericson, Real-Time Collision Detection, 5.1.5; an
// axis-aligned bounding-box tree built once per surface makes a query on a bone of
// tens of thousands of triangles take microseconds.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "reconsim/model/BoneMesh.h"

namespace reconsim {

// The closest point of triangle abc to p (any triangle: a degenerate one, whose
// vertices are collinear or equal, is taken as its edges).
Eigen::Vector3d closest_point_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                          const Eigen::Vector3d& b, const Eigen::Vector3d& c);

struct SurfacePoint {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  double distance = 0.0;  // from the query point
  int mesh = -1;          // which of the meshes
  int polygon = -1;       // index into that mesh's polygons
  int triangle = -1;      // index into MeshClosestPoint::triangle()
};

class MeshClosestPoint {
 public:
  // One triangle of the fan triangulation, with the polygon it came from.
  struct Triangle {
    Eigen::Vector3d a = Eigen::Vector3d::Zero();
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    int mesh = -1;
    int polygon = -1;
  };

  // Throws std::invalid_argument when there is no polygon at all (an empty mesh,
  // or no meshes), or a polygon has fewer than 3 vertices, an index out of range
  // or a vertex that is not finite. Of several meshes, empty ones are allowed
  // while another has polygons (a segment may have several bones).
  explicit MeshClosestPoint(const BoneMesh& mesh);
  explicit MeshClosestPoint(const std::vector<BoneMesh>& meshes);

  // The closest point of the surface to `query` (finite, or std::invalid_argument).
  // Of triangles equally close, the one with the lowest index: the result is the
  // same as a search of every triangle in order.
  SurfacePoint closest(const Eigen::Vector3d& query) const;

  // The triangles in order: mesh by mesh, polygon by polygon, each polygon's fan
  // (v0 v1 v2), (v0 v2 v3), ...
  int triangle_count() const { return static_cast<int>(triangles_.size()); }
  const Triangle& triangle(int index) const { return triangles_.at(index); }

 private:
  struct Node {
    // The box of the node's triangles, a little padded.
    Eigen::Vector3d min = Eigen::Vector3d::Zero();
    Eigen::Vector3d max = Eigen::Vector3d::Zero();
    int first = 0;              // a leaf's triangles are order_[first, first + count)
    int count = 0;              // 0 for an inner node
    int left = -1, right = -1;  // an inner node's children (indices into nodes_)
  };

  void build();
  int build_node(int first, int count, const std::vector<Eigen::Vector3d>& centroids, int depth);

  std::vector<Triangle> triangles_;
  std::vector<int> order_;  // triangle indices, grouped by leaf
  std::vector<Node> nodes_;
  double padding_ = 0.0;
};

// The closest point on several meshes at once (a segment's bones), for one query.
SurfacePoint closest_point_on_meshes(const std::vector<BoneMesh>& meshes,
                                     const Eigen::Vector3d& query);

}  // namespace reconsim
