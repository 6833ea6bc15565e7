// The sphere against the closed-form shortest path around it: in the plane of P1,
// P2 and the centre, the path is two tangent lines of length sqrt(|P|^2 - R^2) and
// the great-circle arc between the tangent points, R (gamma - acos(R/|P1|) -
// acos(R/|P2|)) the short way (gamma is the angle P1-centre-P2) or R (2 pi - gamma -
// ...) the long way. The quadrant chooses the way; its derivatives are checked by
// finite differences.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "WrapShapeChecks.h"
#include "reconsim/model/Wrap.h"
#include "reconsim/model/wrap/ShapeArcs.h"
#include "reconsim/model/wrap/WrapShapes.h"

namespace reconsim {
namespace {

using wrap::WrapCode;
using wrap::WrapSolution;

constexpr double kPi = 3.14159265358979323846;

WrapObject sphere(double radius, WrapQuadrant quadrant = {}) {
  WrapObject o;
  o.name = "ball";
  o.shape = WrapShape::Sphere;
  o.radius = radius;
  o.quadrant = quadrant;
  return o;
}

// The closed-form geodesic from P1 to P2 around the sphere, the short way or the long.
double geodesic_length(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, double r,
                       bool long_way) {
  const double d1 = p1.norm(), d2 = p2.norm();
  const double gamma = std::atan2(p1.cross(p2).norm(), p1.dot(p2));
  const double turn = (long_way ? 2 * kPi - gamma : gamma) - std::acos(r / d1) - std::acos(r / d2);
  return std::sqrt(d1 * d1 - r * r) + std::sqrt(d2 * d2 - r * r) + r * turn;
}

// r on the sphere, and the straight piece from P to r tangent to it there.
void expect_tangent(const Eigen::Vector3d& p, const Eigen::Vector3d& r, double radius) {
  EXPECT_NEAR(r.norm(), radius, 1e-13);
  EXPECT_NEAR(r.normalized().dot((p - r).normalized()), 0.0, 1e-12);
}

// Random segments that cross a sphere of radius 0.02 m: ends 0.025 to 0.1 m from
// the centre, kept when the segment passes within the radius.
TEST(WrapSphere, UnconstrainedIsTheClosedFormGeodesic) {
  const double r = 0.02;
  const WrapObject ball = sphere(r);
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> dist(0.025, 0.1);
  std::normal_distribution<double> dir(0.0, 1.0);
  int checked = 0;
  while (checked < 200) {
    const Eigen::Vector3d p1 = Eigen::Vector3d(dir(rng), dir(rng), dir(rng)).normalized() * dist(rng);
    const Eigen::Vector3d p2 = Eigen::Vector3d(dir(rng), dir(rng), dir(rng)).normalized() * dist(rng);
    const Eigen::Vector3d d = p2 - p1;
    const double t = std::clamp(-p1.dot(d) / d.squaredNorm(), 0.0, 1.0);
    if ((p1 + t * d).norm() >= r * 0.999) continue;  // misses (or grazes) the sphere
    const WrapSolution s = wrap::wrap_sphere(ball, p1, p2);
    ASSERT_EQ(s.code, WrapCode::Wrapped);
    EXPECT_NEAR(s.wrapped_length(p1, p2), geodesic_length(p1, p2, r, false), 1e-15);
    expect_tangent(p1, s.r1, r);
    expect_tangent(p2, s.r2, r);
    EXPECT_GT(s.arc, 0.0);
    EXPECT_FALSE(s.far_side);
    EXPECT_TRUE(s.stationary);
    EXPECT_EQ(s.pieces, 0);
    // Stationary: the length's gradient is the two tangent lines' directions.
    const Eigen::Matrix<double, 1, 6> g = test::wrapped_length_gradient(s, p1, p2);
    const Eigen::Vector3d u1 = (p1 - s.r1).normalized(), u2 = (p2 - s.r2).normalized();
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(g(i), u1[i], 1e-9);
      EXPECT_NEAR(g(3 + i), u2[i], 1e-9);
    }
    ++checked;
  }
}

TEST(WrapSphere, InsideAndMissingSegmentsDoNotWrap) {
  const WrapObject ball = sphere(1.0);
  EXPECT_EQ(wrap::wrap_sphere(ball, {0.5, 0, 0}, {3, 0.1, 0}).code, WrapCode::Inside);
  EXPECT_EQ(wrap::wrap_sphere(ball, {-3, 0.1, 0}, {0, 0.9, 0.1}).code, WrapCode::Inside);
  // The line misses the sphere.
  EXPECT_EQ(wrap::wrap_sphere(ball, {-3, 1.2, 0}, {3, 1.2, 0}).code, WrapCode::NoWrap);
  // The line crosses the sphere, but not between the two points.
  EXPECT_EQ(wrap::wrap_sphere(ball, {1.5, 0, 0}, {3, 0.2, 0}).code, WrapCode::NoWrap);
  // A quadrant does not make a wrap where the segment misses.
  EXPECT_EQ(wrap::wrap_sphere(sphere(1.0, {1, -1}), {-3, 1.2, 0}, {3, 1.2, 0}).code,
            WrapCode::NoWrap);
}

// Points in the plane z = 0 just above the x axis: unconstrained the path goes over
// +y, the short way; with quadrant -y it must go round under the sphere.
TEST(WrapSphere, QuadrantChoosesTheSide) {
  const double r = 1.0;
  const Eigen::Vector3d p1(-3, 0.2, 0), p2(2.5, 0.3, 0);
  const WrapSolution free = wrap::wrap_sphere(sphere(r), p1, p2);
  ASSERT_EQ(free.code, WrapCode::Wrapped);
  EXPECT_GT(free.r1.y(), 0.0);
  EXPECT_GT(free.r2.y(), 0.0);
  EXPECT_NEAR(free.wrapped_length(p1, p2), geodesic_length(p1, p2, r, false), 1e-14);

  const WrapSolution under = wrap::wrap_sphere(sphere(r, {1, -1}), p1, p2);
  // Neither point is on the -y side: a candidate, not mandatory.
  ASSERT_EQ(under.code, WrapCode::Wrapped);
  EXPECT_LT(under.r1.y(), 0.0);
  EXPECT_LT(under.r2.y(), 0.0);
  EXPECT_FALSE(under.far_side);
  EXPECT_TRUE(under.stationary);
  EXPECT_NEAR(under.wrapped_length(p1, p2), geodesic_length(p1, p2, r, true), 1e-14);
  expect_tangent(p1, under.r1, r);
  expect_tangent(p2, under.r2, r);

  // With +y, where the free path goes anyway, and P1 on that side: mandatory, the same path.
  const WrapSolution over = wrap::wrap_sphere(sphere(r, {1, +1}), p1, p2);
  EXPECT_EQ(over.code, WrapCode::Mandatory);
  EXPECT_NEAR(over.wrapped_length(p1, p2), free.wrapped_length(p1, p2), 1e-14);
}

// Points close to the sphere, 60 degrees apart, with the quadrant forbidding the
// short way: the path goes 264.5 degrees round. OpenSim's arc would be negative here.
TEST(WrapSphere, FarSideArcIsTheLongGeodesicAndPositive) {
  const double r = 1.0;
  const Eigen::Vector3d p1(1.05, 0, 0);
  const Eigen::Vector3d p2 = 1.05 * Eigen::Vector3d(std::cos(kPi / 3), std::sin(kPi / 3), 0);
  const WrapSolution s = wrap::wrap_sphere(sphere(r, {0, -1}), p1, p2);
  ASSERT_TRUE(s.wraps());
  EXPECT_TRUE(s.far_side);
  EXPECT_GT(s.arc, kPi * r);
  EXPECT_NEAR(s.wrapped_length(p1, p2), geodesic_length(p1, p2, r, true), 1e-14);
  expect_tangent(p1, s.r1, r);
  expect_tangent(p2, s.r2, r);
  EXPECT_TRUE(s.stationary);
  // The drawn arc passes on the -x side.
  Eigen::Vector3d points[41];
  wrap::sphere_arc_points(sphere(r, {0, -1}), p1, p2, s, 41, points);
  EXPECT_NEAR(points[20].x(), -std::cos(kPi / 6), 1e-12);  // at 210 degrees
}

// A line through the centre: every plane through it gives the same length; the
// plane is fixed (the same at every call) and the length the closed form's.
TEST(WrapSphere, LineThroughTheCentreGetsAFixedPlane) {
  const double r = 0.5;
  const Eigen::Vector3d p1(-2, 0, 0), p2(1.5, 0, 0);
  const WrapSolution a = wrap::wrap_sphere(sphere(r), p1, p2);
  const WrapSolution b = wrap::wrap_sphere(sphere(r), p1, p2);
  ASSERT_TRUE(a.wraps());
  EXPECT_EQ(a.r1, b.r1);
  EXPECT_EQ(a.r2, b.r2);
  EXPECT_NEAR(a.wrapped_length(p1, p2), geodesic_length(p1, p2, r, false), 1e-14);
  expect_tangent(p1, a.r1, r);
  expect_tangent(p2, a.r2, r);
  // A quadrant puts the plane through its axis, and the path on its side.
  const WrapSolution c = wrap::wrap_sphere(sphere(r, {2, -1}), p1, p2);
  ASSERT_TRUE(c.wraps());
  EXPECT_LT(c.r1.z(), -0.1);
  EXPECT_LT(c.r2.z(), -0.1);
  EXPECT_NEAR(c.wrapped_length(p1, p2), geodesic_length(p1, p2, r, false), 1e-14);
}

TEST(WrapSphere, DerivativesMatchFiniteDifferences) {
  struct Case {
    WrapQuadrant quadrant;
    Eigen::Vector3d p1, p2;
  };
  const Case cases[] = {
      {{}, {-0.05, 0.004, 0.01}, {0.04, 0.006, -0.02}},
      {{}, {0.03, -0.04, 0.002}, {-0.01, 0.05, 0.03}},
      {{1, -1}, {-0.06, 0.004, 0.01}, {0.05, 0.008, -0.003}},
      {{0, -1}, {0.021, 0.0, 0.001}, {0.0105, 0.0182, -0.001}},
      {{2, +1}, {-0.05, 0.01, -0.004}, {0.05, -0.01, 0.002}},
  };
  int i = 0;
  for (const Case& c : cases) {
    const WrapObject ball = sphere(0.02, c.quadrant);
    const auto call = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
      return wrap::wrap_sphere(ball, a, b);
    };
    test::expect_derivatives_match(call, c.p1, c.p2, 1e-7, 2e-8, "case " + std::to_string(i++));
  }
}

TEST(WrapSphere, ArcPointsFollowTheGreatCircle) {
  const double r = 0.02;
  const WrapObject ball = sphere(r, {1, -1});
  const Eigen::Vector3d p1(-0.06, 0.004, 0.01), p2(0.05, 0.008, -0.003);
  const WrapSolution s = wrap::wrap_sphere(ball, p1, p2);
  ASSERT_TRUE(s.wraps());
  constexpr int kCount = 400;
  Eigen::Vector3d points[kCount];
  wrap::sphere_arc_points(ball, p1, p2, s, kCount, points);
  EXPECT_EQ(points[0], s.r1);
  EXPECT_EQ(points[kCount - 1], s.r2);
  double polyline = 0.0;
  for (int i = 0; i < kCount; ++i) {
    EXPECT_NEAR(points[i].norm(), r, 1e-14);
    EXPECT_LT(points[i].y(), 0.0);  // the allowed side
    if (i > 0) polyline += (points[i] - points[i - 1]).norm();
  }
  // Chords of the arc: shorter than it by about arc^3 / (24 r^2 (n-1)^2).
  EXPECT_LT(polyline, s.arc);
  EXPECT_NEAR(polyline, s.arc, 1e-8);
}

}  // namespace
}  // namespace reconsim
