// The closest point on a bone surface (model/MeshClosestPoint.h): geometry facts on
// a unit cube, Ericson's triangle test against dense sampling, the tree against a
// search of every triangle on a polygonized sphere, degenerate input and errors.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <stdexcept>

#include "reconsim/model/MeshClosestPoint.h"
#include "reconsim/model/Units.h"

namespace reconsim {
namespace {

// The cube [0, 1]^3 as six quads, outward order. Polygon k: 0 x=0, 1 x=1, 2 y=0,
// 3 y=1, 4 z=0, 5 z=1.
BoneMesh unit_cube(const Eigen::Vector3d& offset = Eigen::Vector3d::Zero()) {
  BoneMesh mesh;
  for (int i = 0; i < 8; ++i) {
    mesh.vertices.push_back(offset + Eigen::Vector3d(i & 1, (i >> 1) & 1, (i >> 2) & 1));
  }
  mesh.polygons = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                   {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  return mesh;
}

// A sphere of `radius` as latitude-longitude quads with triangle fans at the poles.
BoneMesh sphere(double radius, int rings, int sectors) {
  BoneMesh mesh;
  mesh.vertices.push_back({0, 0, radius});
  for (int r = 1; r < rings; ++r) {
    const double polar = kPi * r / rings;
    for (int s = 0; s < sectors; ++s) {
      const double azimuth = 2 * kPi * s / sectors;
      mesh.vertices.push_back(radius * Eigen::Vector3d(std::sin(polar) * std::cos(azimuth),
                                                       std::sin(polar) * std::sin(azimuth),
                                                       std::cos(polar)));
    }
  }
  mesh.vertices.push_back({0, 0, -radius});
  const int south = static_cast<int>(mesh.vertices.size()) - 1;
  auto at = [&](int ring, int s) { return 1 + (ring - 1) * sectors + (s % sectors); };
  for (int s = 0; s < sectors; ++s) mesh.polygons.push_back({0, at(1, s), at(1, s + 1)});
  for (int r = 1; r + 1 < rings; ++r) {
    for (int s = 0; s < sectors; ++s) {
      mesh.polygons.push_back({at(r, s), at(r + 1, s), at(r + 1, s + 1), at(r, s + 1)});
    }
  }
  for (int s = 0; s < sectors; ++s) {
    mesh.polygons.push_back({south, at(rings - 1, s + 1), at(rings - 1, s)});
  }
  return mesh;
}

// Every triangle of the meshes' fans in order, closest by a strict <: what the tree
// must reproduce exactly.
SurfacePoint brute_force(const std::vector<BoneMesh>& meshes, const Eigen::Vector3d& p) {
  SurfacePoint best;
  double best2 = HUGE_VAL;
  int t = 0;
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    for (std::size_t k = 0; k < meshes[m].polygons.size(); ++k) {
      const auto& poly = meshes[m].polygons[k];
      const auto& v = meshes[m].vertices;
      for (std::size_t i = 1; i + 1 < poly.size(); ++i, ++t) {
        const Eigen::Vector3d q =
            closest_point_on_triangle(p, v[poly[0]], v[poly[i]], v[poly[i + 1]]);
        const double d2 = (p - q).squaredNorm();
        if (d2 < best2) {
          best2 = d2;
          best = {q, std::sqrt(d2), static_cast<int>(m), static_cast<int>(k), t};
        }
      }
    }
  }
  return best;
}

double distance_to_triangle(const Eigen::Vector3d& p, const MeshClosestPoint::Triangle& t) {
  return (closest_point_on_triangle(p, t.a, t.b, t.c) - p).norm();
}

TEST(MeshClosestPoint, UnitCubeFacesEdgesCornersAndInsidePoints) {
  const MeshClosestPoint cube(unit_cube());
  EXPECT_EQ(cube.triangle_count(), 12);
  struct Case {
    Eigen::Vector3d query, expected;
    int polygon;  // -1: any of the polygons meeting there
  };
  const Case cases[] = {
      {{0.5, 0.25, 3.0}, {0.5, 0.25, 1.0}, 5},    // above the top face
      {{-2.0, 0.3, 0.6}, {0.0, 0.3, 0.6}, 0},     // beside the x = 0 face
      {{0.4, 1.5, 0.7}, {0.4, 1.0, 0.7}, 3},      // beside the y = 1 face
      {{2.0, 0.5, 2.0}, {1.0, 0.5, 1.0}, -1},     // beyond an edge
      {{0.3, -1.0, -1.0}, {0.3, 0.0, 0.0}, -1},   // beyond another edge
      {{2.0, 3.0, 4.0}, {1.0, 1.0, 1.0}, -1},     // beyond a corner
      {{-1.0, -0.5, -2.0}, {0.0, 0.0, 0.0}, -1},  // beyond the opposite corner
      {{0.5, 0.5, 0.9}, {0.5, 0.5, 1.0}, 5},      // inside, near the top
      {{0.2, 0.45, 0.5}, {0.0, 0.45, 0.5}, 0},    // inside, near x = 0
      {{0.6, 0.97, 0.4}, {0.6, 1.0, 0.4}, 3},     // inside, near y = 1
  };
  for (const Case& c : cases) {
    const SurfacePoint s = cube.closest(c.query);
    EXPECT_LT((s.point - c.expected).norm(), 1e-15) << c.query.transpose();
    EXPECT_NEAR(s.distance, (c.query - c.expected).norm(), 1e-15) << c.query.transpose();
    EXPECT_EQ(s.mesh, 0);
    if (c.polygon >= 0) {
      EXPECT_EQ(s.polygon, c.polygon) << c.query.transpose();
    }
    EXPECT_EQ(cube.triangle(s.triangle).polygon, s.polygon);
  }
  // A point on the surface is its own closest point.
  const SurfacePoint on = cube.closest({1.0, 0.25, 0.75});
  EXPECT_LT(on.distance, 1e-15);
  EXPECT_LT((on.point - Eigen::Vector3d(1.0, 0.25, 0.75)).norm(), 1e-15);
  EXPECT_EQ(on.polygon, 1);
}

TEST(MeshClosestPoint, TriangleClosestPointIsNoFartherThanAnySampleOfTheTriangle) {
  // Ericson's region test against dense barycentric sampling (edges and corners
  // included): never farther than a sample, and no sample much nearer.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto random_point = [&] { return Eigen::Vector3d(u(rng), u(rng), u(rng)); };
  const int n = 60;
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector3d a = random_point(), b = random_point(), c = random_point();
    const Eigen::Vector3d p = 2.0 * random_point();
    const Eigen::Vector3d q = closest_point_on_triangle(p, a, b, c);
    const double d = (p - q).norm();
    double sampled = HUGE_VAL;
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; i + j <= n; ++j) {
        const Eigen::Vector3d s = a + (b - a) * (double(i) / n) + (c - a) * (double(j) / n);
        sampled = std::min(sampled, (p - s).norm());
      }
    }
    EXPECT_LE(d, sampled + 1e-14) << "trial " << trial;
    // The grid is at most (edge / n) from any triangle point.
    const double spacing = std::max({(b - a).norm(), (c - a).norm(), (c - b).norm()}) / n;
    EXPECT_GE(d, sampled - spacing) << "trial " << trial;
    // q is in the triangle: barycentric coordinates in [0, 1] up to rounding.
    const Eigen::Vector3d normal = (b - a).cross(c - a);
    EXPECT_LT(std::abs((q - a).dot(normal.normalized())), 1e-12);
    const double area = normal.norm();
    const double alpha = (b - q).cross(c - q).dot(normal) / (area * area);
    const double beta = (c - q).cross(a - q).dot(normal) / (area * area);
    EXPECT_GE(alpha, -1e-9);
    EXPECT_GE(beta, -1e-9);
    EXPECT_LE(alpha + beta, 1.0 + 1e-9);
  }
}

TEST(MeshClosestPoint, SphereTreeEqualsBruteForceExactlyAtAThousandRandomPoints) {
  const int rings = 24;
  const std::vector<BoneMesh> meshes{sphere(0.05, rings, 2 * rings)};
  const MeshClosestPoint tree(meshes);
  ASSERT_EQ(tree.triangle_count(), 2 * (2 * rings) * (rings - 1));
  std::mt19937 rng(20261213);
  std::uniform_real_distribution<double> u(-0.12, 0.12);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; i < 1000; ++i) {
    // Half anywhere around the sphere, half within a millimetre of its surface.
    Eigen::Vector3d p(u(rng), u(rng), u(rng));
    if (i % 2 == 1) {
      const Eigen::Vector3d direction = Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
      p = direction.normalized() * (0.05 + 0.001 * unit(rng));
    }
    const SurfacePoint fast = tree.closest(p);
    const SurfacePoint slow = brute_force(meshes, p);
    ASSERT_EQ(fast.triangle, slow.triangle) << "point " << i;
    ASSERT_EQ(fast.point, slow.point) << "point " << i;
    ASSERT_EQ(fast.distance, slow.distance) << "point " << i;
    ASSERT_EQ(fast.polygon, slow.polygon) << "point " << i;
    // The result is on the mesh: on its own triangle.
    EXPECT_LT(distance_to_triangle(fast.point, tree.triangle(fast.triangle)), 1e-12);
    // And near the exact sphere: the facets are within r (1 - cos(pi / rings)) of it.
    EXPECT_LE(std::abs(fast.point.norm() - 0.05), 0.05 * (1 - std::cos(kPi / rings)) + 1e-15);
  }
}

TEST(MeshClosestPoint, DegenerateTrianglesAreTheirEdges) {
  const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), c(2, 0, 0);
  EXPECT_LT(
      (closest_point_on_triangle({1.5, 1.0, 0.0}, a, b, c) - Eigen::Vector3d(1.5, 0, 0)).norm(),
      1e-15);
  EXPECT_LT((closest_point_on_triangle({3.0, 1.0, 0.0}, a, c, b) - c).norm(), 1e-15);
  const Eigen::Vector3d point(0.3, 0.2, 0.1);
  EXPECT_EQ(closest_point_on_triangle({1, 1, 1}, point, point, point), point);
  EXPECT_EQ(closest_point_on_triangle({1, 1, 1}, a, a, b), Eigen::Vector3d(1, 0, 0));

  // A mesh with a collinear polygon and a repeated vertex still answers.
  BoneMesh mesh = unit_cube();
  mesh.vertices.push_back({0.5, 0.5, 2.0});
  mesh.vertices.push_back({0.5, 0.5, 3.0});
  mesh.vertices.push_back({0.5, 0.5, 4.0});
  mesh.polygons.push_back({8, 9, 10});
  mesh.polygons.push_back({8, 8, 8});
  const MeshClosestPoint tree(mesh);
  const SurfacePoint s = tree.closest({0.5, 0.6, 2.5});
  EXPECT_LT((s.point - Eigen::Vector3d(0.5, 0.5, 2.5)).norm(), 1e-15);
  EXPECT_EQ(s.polygon, 6);
  EXPECT_EQ(tree.closest({0.5, 0.5, 1.8}).polygon, 6);
  EXPECT_EQ(tree.closest({0.5, 0.5, 1.2}).polygon, 5);
}

TEST(MeshClosestPoint, SeveralMeshesGiveTheNearestMeshAndEmptyOnesAreSkipped) {
  const std::vector<BoneMesh> meshes{unit_cube(), BoneMesh{}, unit_cube({3.0, 0.0, 0.0})};
  const MeshClosestPoint tree(meshes);
  EXPECT_EQ(tree.triangle_count(), 24);
  const SurfacePoint right = tree.closest({2.8, 0.5, 0.5});
  EXPECT_EQ(right.mesh, 2);
  EXPECT_EQ(right.polygon, 0);
  EXPECT_LT((right.point - Eigen::Vector3d(3.0, 0.5, 0.5)).norm(), 1e-15);
  const SurfacePoint left = closest_point_on_meshes(meshes, {1.4, 0.5, 0.5});
  EXPECT_EQ(left.mesh, 0);
  EXPECT_NEAR(left.distance, 0.4, 1e-15);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 5.0);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d p(u(rng), u(rng) - 2.0, u(rng) - 2.0);
    const SurfacePoint fast = tree.closest(p);
    const SurfacePoint slow = brute_force(meshes, p);
    ASSERT_EQ(fast.triangle, slow.triangle);
    ASSERT_EQ(fast.point, slow.point);
    ASSERT_EQ(fast.mesh, slow.mesh);
  }
}

TEST(MeshClosestPoint, BadMeshesAndQueriesAreClearErrors) {
  auto message = [](auto&& make) -> std::string {
    try {
      make();
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_EQ(message([] { MeshClosestPoint{BoneMesh{}}; }), "the bone mesh has no polygons");
  BoneMesh points_only;
  points_only.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  EXPECT_EQ(message([&] { MeshClosestPoint{points_only}; }), "the bone mesh has no polygons");
  EXPECT_EQ(message([] { MeshClosestPoint{std::vector<BoneMesh>{}}; }),
            "no bone mesh to find a closest point on");
  EXPECT_EQ(message([] {
              MeshClosestPoint{std::vector<BoneMesh>{BoneMesh{}, BoneMesh{}}};
            }),
            "the bone mesh has no polygons");

  BoneMesh bad_index = unit_cube();
  bad_index.polygons[2][1] = 8;
  EXPECT_EQ(message([&] { MeshClosestPoint{bad_index}; }),
            "polygon 3 of mesh 1 uses vertex 9 of 8");
  BoneMesh two_vertices = unit_cube();
  two_vertices.polygons.push_back({0, 1});
  EXPECT_EQ(message([&] { MeshClosestPoint{two_vertices}; }),
            "polygon 7 of mesh 1 has fewer than 3 vertices");
  BoneMesh not_finite = unit_cube();
  not_finite.vertices[7].z() = std::nan("");
  EXPECT_EQ(message([&] { MeshClosestPoint{not_finite}; }),
            "polygon 2 of mesh 1 has a vertex that is not a finite point");

  const MeshClosestPoint cube(unit_cube());
  EXPECT_EQ(message([&] {
              cube.closest({0.0, HUGE_VAL, 0.0});
            }),
            "the query point is not a finite point");
  EXPECT_THROW(cube.triangle(12), std::out_of_range);
}

}  // namespace
}  // namespace reconsim
