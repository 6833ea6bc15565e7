// Mesh facts (model/MeshFacts.h): exact enclosed volumes of cubes and tetrahedra, the
// sign of an inward-facing surface, and each kind of defect the manifold check reports:
// an open box, a face turned inside out, three faces on one edge, two solids touching at a
// vertex, a polygon repeating a vertex; bad input errors.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "reconsim/model/MeshFacts.h"

namespace reconsim {
namespace {

// The box [0, sx] x [0, sy] x [0, sz] + offset as six quads, counter-clockwise seen from
// outside. Vertex i is at (i & 1, (i >> 1) & 1, (i >> 2) & 1) scaled. Polygon k: 0 x=0,
// 1 x=1, 2 y=0, 3 y=1, 4 z=0, 5 z=1.
BoneMesh box(const Eigen::Vector3d& size = Eigen::Vector3d::Ones(),
             const Eigen::Vector3d& offset = Eigen::Vector3d::Zero()) {
  BoneMesh mesh;
  for (int i = 0; i < 8; ++i) {
    mesh.vertices.push_back(offset +
                            Eigen::Vector3d(i & 1, (i >> 1) & 1, (i >> 2) & 1).cwiseProduct(size));
  }
  mesh.polygons = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                   {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  return mesh;
}

// The same surface as triangles (each quad split along its other diagonal than a fan's).
BoneMesh as_triangles(const BoneMesh& mesh) {
  BoneMesh triangles = mesh;
  triangles.polygons.clear();
  for (const std::vector<int>& quad : mesh.polygons) {
    triangles.polygons.push_back({quad[0], quad[1], quad[3]});
    triangles.polygons.push_back({quad[1], quad[2], quad[3]});
  }
  return triangles;
}

// The tetrahedron a b c d, with outward faces when (b - a) x (c - a) points towards d
// (det[b - a, c - a, d - a] > 0).
BoneMesh tetrahedron(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                     const Eigen::Vector3d& d) {
  BoneMesh mesh;
  mesh.vertices = {a, b, c, d};
  mesh.polygons = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  return mesh;
}

BoneMesh reversed(BoneMesh mesh) {
  for (std::vector<int>& polygon : mesh.polygons) std::reverse(polygon.begin(), polygon.end());
  return mesh;
}

TEST(MeshFacts, UnitCubeEnclosesOneCubicUnit) {
  EXPECT_NEAR(enclosed_volume(box()), 1.0, 1e-15);
  EXPECT_NEAR(enclosed_volume(as_triangles(box())), 1.0, 1e-15);
  EXPECT_FALSE(find_open_edge(box()));
  EXPECT_FALSE(find_manifold_problem(box()));
  EXPECT_FALSE(find_manifold_problem(as_triangles(box())));
}

TEST(MeshFacts, BoxFarFromTheOriginKeepsItsDigits) {
  // A 2 cm x 3 cm x 5 cm box 1 km away: 3e-5 m^3 exactly, to the last digits.
  const BoneMesh far_box = box({0.02, 0.03, 0.05}, {1000.0, -1000.0, 1000.0});
  EXPECT_NEAR(enclosed_volume(far_box), 0.02 * 0.03 * 0.05, 1e-15);
}

TEST(MeshFacts, InwardFacingSurfaceHasNegativeVolume) {
  EXPECT_NEAR(enclosed_volume(reversed(box())), -1.0, 1e-15);
  // Turned inside out as a whole, it is still consistently oriented.
  EXPECT_FALSE(find_manifold_problem(reversed(box())));
}

TEST(MeshFacts, CornerTetrahedronIsOneSixthOfItsBox) {
  const double a = 0.3, b = 0.5, c = 0.7;
  const BoneMesh corner = tetrahedron({0, 0, 0}, {a, 0, 0}, {0, b, 0}, {0, 0, c});
  EXPECT_NEAR(enclosed_volume(corner), a * b * c / 6.0, 1e-16);
  EXPECT_FALSE(find_manifold_problem(corner));
}

TEST(MeshFacts, AnyTetrahedronIsItsDeterminantOverSix) {
  std::mt19937 random(8);
  std::uniform_real_distribution<double> coordinate(-2.0, 2.0);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::Vector3d v[4];
    for (Eigen::Vector3d& p : v) p = {coordinate(random), coordinate(random), coordinate(random)};
    Eigen::Matrix3d edges;
    edges << v[1] - v[0], v[2] - v[0], v[3] - v[0];
    const double det = edges.determinant();
    // Outward order needs d on the positive side of (b - a) x (c - a): swap b and c if not.
    const BoneMesh tet =
        det > 0 ? tetrahedron(v[0], v[1], v[2], v[3]) : tetrahedron(v[0], v[2], v[1], v[3]);
    EXPECT_NEAR(enclosed_volume(tet), std::abs(det) / 6.0, 1e-13) << "trial " << trial;
  }
}

TEST(MeshFacts, OpenBoxIsReportedAtItsRim) {
  BoneMesh open_box = box();
  open_box.polygons.pop_back();  // the lid, z = 1
  // Polygon 0 (x = 0: 0 4 6 2) is the first to reach the rim, along its edge 4 -> 6.
  const auto open = find_open_edge(open_box);
  ASSERT_TRUE(open);
  EXPECT_NE(open->find("edge (4, 6) is in 1 polygon (polygon 0)"), std::string::npos) << *open;
  EXPECT_NE(open->find("open"), std::string::npos) << *open;
  const auto problem = find_manifold_problem(open_box);
  ASSERT_TRUE(problem);
  EXPECT_EQ(*problem, *open);
}

TEST(MeshFacts, FaceTurnedInsideOutIsReported) {
  BoneMesh mesh = box();
  std::reverse(mesh.polygons[5].begin(), mesh.polygons[5].end());
  // Still closed: every edge is in two polygons.
  EXPECT_FALSE(find_open_edge(mesh));
  const auto problem = find_manifold_problem(mesh);
  ASSERT_TRUE(problem);
  EXPECT_NE(problem->find("orientations disagree"), std::string::npos) << *problem;
  EXPECT_NE(problem->find("edge (6, 7) runs the same way in polygons 3 and 5"), std::string::npos)
      << *problem;
}

TEST(MeshFacts, ThreeFacesOnOneEdgeAreReported) {
  // A tetrahedron with a fin: its edge (0, 1) carries three triangles.
  BoneMesh mesh = tetrahedron({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1});
  mesh.vertices.push_back({0.5, -1, 0});
  mesh.polygons.push_back({0, 1, 4});
  const auto problem = find_open_edge(mesh);
  ASSERT_TRUE(problem);
  EXPECT_NE(problem->find("is in 3 polygons"), std::string::npos) << *problem;
  EXPECT_NE(problem->find("more than two faces"), std::string::npos) << *problem;
}

TEST(MeshFacts, SolidsTouchingAtAVertexAreNotAManifold) {
  // Two closed tetrahedra sharing only vertex 0: every edge is fine, vertex 0 is not.
  BoneMesh mesh = tetrahedron({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1});
  const BoneMesh other = tetrahedron({0, 0, 0}, {0, -1, 0}, {-1, 0, 0}, {0, 0, -1});
  mesh.vertices.insert(mesh.vertices.end(), other.vertices.begin() + 1, other.vertices.end());
  for (std::vector<int> polygon : other.polygons) {
    for (int& index : polygon) index = index == 0 ? 0 : index + 3;
    mesh.polygons.push_back(polygon);
  }
  EXPECT_FALSE(find_open_edge(mesh));
  const auto problem = find_manifold_problem(mesh);
  ASSERT_TRUE(problem);
  EXPECT_NE(problem->find("vertex 0 joins 6 polygons"), std::string::npos) << *problem;
  // Each part is one sixth; the volume is still their sum.
  EXPECT_NEAR(enclosed_volume(mesh), 2.0 / 6.0, 1e-15);
}

TEST(MeshFacts, PolygonRepeatingAVertexIsReported) {
  BoneMesh mesh = box();
  mesh.polygons[2] = {0, 1, 5, 1};
  const auto problem = find_manifold_problem(mesh);
  ASSERT_TRUE(problem);
  EXPECT_NE(problem->find("polygon 2 uses vertex 1 more than once"), std::string::npos) << *problem;
}

TEST(MeshFacts, EmptyMeshIsReportedAndEnclosesNothing) {
  EXPECT_EQ(enclosed_volume(BoneMesh{}), 0.0);
  EXPECT_EQ(find_open_edge(BoneMesh{}).value_or(""), "the mesh has no polygons");
  EXPECT_EQ(find_manifold_problem(BoneMesh{}).value_or(""), "the mesh has no polygons");
}

TEST(MeshFacts, BadInputIsRejected) {
  BoneMesh out_of_range = box();
  out_of_range.polygons[3][1] = 8;
  BoneMesh negative = box();
  negative.polygons[0][0] = -1;
  BoneMesh two_vertices = box();
  two_vertices.polygons[1] = {1, 3};
  BoneMesh not_finite = box();
  not_finite.vertices[7].y() = std::numeric_limits<double>::quiet_NaN();
  for (const BoneMesh* bad : {&out_of_range, &negative, &two_vertices, &not_finite}) {
    EXPECT_THROW(enclosed_volume(*bad), std::invalid_argument);
    EXPECT_THROW(find_open_edge(*bad), std::invalid_argument);
    EXPECT_THROW(find_manifold_problem(*bad), std::invalid_argument);
  }
  try {
    enclosed_volume(out_of_range);
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("polygon 3 uses vertex 8, but the mesh has 8"),
              std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace reconsim
