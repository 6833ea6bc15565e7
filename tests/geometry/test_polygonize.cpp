#include <gtest/gtest.h>

#include <cmath>

#include "reconsim/geometry/MeshTopology.h"
#include "reconsim/geometry/Polygonize.h"

namespace reconsim {
namespace {

using V = Eigen::Vector3d;

ImplicitShape ball(double radius) {
  ImplicitShape s;
  s.add(Capsule{V(0.01, -0.02, 0.03), V(0.01, -0.02, 0.03), radius, radius}, 0.0);
  return s;
}

TEST(Polygonize, ABallBecomesAClosedOutwardSphereOfTheRightSize) {
  SurfaceOptions options;
  options.voxel_size = 0.001;
  options.target_triangles = 1500;
  const double r = 0.02;
  const BoneMesh mesh = polygonize(ball(r), options);
  const MeshTopology t = analyze_topology(mesh);
  EXPECT_TRUE(t.closed_and_oriented()) << t.summary();
  EXPECT_EQ(t.components, 1u);
  EXPECT_EQ(t.euler_characteristic, 2);
  EXPECT_NEAR(static_cast<double>(t.triangles), 1500.0, 30.0);
  EXPECT_NEAR(t.volume, 4.0 / 3.0 * M_PI * r * r * r, 0.03 * 4.0 / 3.0 * M_PI * r * r * r);
  ASSERT_EQ(mesh.normals.size(), mesh.vertices.size());
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    const V radial = mesh.vertices[v] - V(0.01, -0.02, 0.03);
    EXPECT_NEAR(radial.norm(), r, 0.0004) << v;
    EXPECT_GT(mesh.normals[v].dot(radial.normalized()), 0.95) << "normals point outward";
  }
}

TEST(Polygonize, TheSameShapeGivesTheSameMesh) {
  SurfaceOptions options;
  options.voxel_size = 0.0015;
  options.target_triangles = 800;
  ImplicitShape shape = ball(0.02);
  shape.add(Capsule{V(0, 0, 0), V(0, -0.08, 0), 0.01, 0.008}, 0.006);
  EXPECT_EQ(polygonize(shape, options), polygonize(shape, options));
}

TEST(Polygonize, CoordinatesAreRoundedToTheirDecimals) {
  SurfaceOptions options;
  options.voxel_size = 0.002;
  options.target_triangles = 300;
  options.coordinate_decimals = 4;
  const BoneMesh mesh = polygonize(ball(0.02), options);
  for (const V& v : mesh.vertices) {
    for (int k = 0; k < 3; ++k) EXPECT_EQ(v[k], std::round(v[k] * 1e4) / 1e4);
  }
}

TEST(Polygonize, BadInputIsRefused) {
  SurfaceOptions options;
  EXPECT_THROW(polygonize(ImplicitShape(), options), std::invalid_argument);
  options.voxel_size = 0.0;
  EXPECT_THROW(polygonize(ball(0.02), options), std::invalid_argument);
  options.voxel_size = 0.001;
  options.coordinate_decimals = 0;
  EXPECT_THROW(polygonize(ball(0.02), options), std::invalid_argument);
}

TEST(MeshTopology, FindsHolesFlipsAndDegenerateTriangles) {
  BoneMesh tetra;
  tetra.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  tetra.polygons = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  MeshTopology t = analyze_topology(tetra);
  EXPECT_TRUE(t.closed_and_oriented()) << t.summary();
  EXPECT_NEAR(t.volume, 1.0 / 6.0, 1e-15);
  EXPECT_EQ(t.euler_characteristic, 2);
  EXPECT_EQ(t.components, 1u);

  BoneMesh open = tetra;
  open.polygons.pop_back();
  t = analyze_topology(open);
  EXPECT_EQ(t.boundary_edges, 3u);
  EXPECT_FALSE(t.closed_and_oriented());

  BoneMesh flipped = tetra;
  std::swap(flipped.polygons[3][0], flipped.polygons[3][1]);
  t = analyze_topology(flipped);
  EXPECT_EQ(t.misoriented_edges, 3u);
  EXPECT_FALSE(t.closed_and_oriented());

  BoneMesh inward = tetra;
  for (std::vector<int>& p : inward.polygons) std::swap(p[0], p[1]);
  t = analyze_topology(inward);
  EXPECT_TRUE(t.closed_and_oriented());
  EXPECT_LT(t.volume, 0.0);

  BoneMesh degenerate = tetra;
  degenerate.vertices.push_back({0.5, 0.5, 0.0});  // on the edge 1-2
  degenerate.polygons.push_back({1, 4, 2});
  t = analyze_topology(degenerate);
  EXPECT_EQ(t.degenerate_triangles, 1u);
  EXPECT_GT(t.non_manifold_edges + t.boundary_edges, 0u);

  BoneMesh extra = tetra;
  extra.vertices.push_back({5, 5, 5});
  EXPECT_EQ(analyze_topology(extra).unused_vertices, 1u);
}

}  // namespace
}  // namespace reconsim
