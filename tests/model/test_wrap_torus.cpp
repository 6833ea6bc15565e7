// The torus (OpenSim's construction: a cylinder of the tube's radius along the ring
// where the line passes nearest it, wrapped on the side facing the torus's centre)
// against a brute-force construction of the same path that shares no code with it:
//  * the ring point nearest the line by sampling the whole ring densely (the global
//    minimum of the distance from ring points to the line, where the shape runs a
//    Newton along the line from each end), then a golden-section refinement;
//  * the shortest path P1 -> surface -> P2 over that cylinder's inner side by a
//    direct search over the four surface coordinates of the points where it meets
//    and leaves the surface (angle and height of each: a grid, then a shrinking
//    pattern search), with no tangency imposed, where the shape uses the cylinder
//    code's closed-form unrolled geodesic.
// The geodesic cylinder must agree with it; OpenSim's construction (one-wrap paths)
// must be no shorter. Derivatives are checked by finite differences of the shape.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <limits>

#include "WrapShapeChecks.h"
#include "reconsim/model/Wrap.h"
#include "reconsim/model/wrap/ShapeArcs.h"
#include "reconsim/model/wrap/WrapShapes.h"

namespace reconsim {
namespace {

using wrap::CylinderTangents;
using wrap::WrapCode;
using wrap::WrapSolution;

constexpr double kPi = 3.14159265358979323846;
constexpr double kRing = 0.05, kTube = 0.01;

WrapObject torus(WrapQuadrant quadrant = {}) {
  WrapObject o;
  o.name = "ring";
  o.shape = WrapShape::Torus;
  o.outer_radius = kRing;
  o.inner_radius = kTube;
  o.quadrant = quadrant;
  return o;
}

// The distance from the ring point at angle phi to the infinite line P1P2.
double ring_to_line(double phi, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2) {
  const Eigen::Vector3d c(kRing * std::cos(phi), kRing * std::sin(phi), 0.0);
  const Eigen::Vector3d d = (p2 - p1).normalized();
  const Eigen::Vector3d v = c - p1;
  return (v - v.dot(d) * d).norm();
}

Eigen::Vector3d brute_ring_point(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2) {
  constexpr int kSamples = 200000;
  int best = 0;
  double least = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kSamples; ++i) {
    const double d = ring_to_line(2 * kPi * i / kSamples, p1, p2);
    if (d < least) least = d, best = i;
  }
  double lo = 2 * kPi * (best - 1) / kSamples, hi = 2 * kPi * (best + 1) / kSamples;
  const double g = (std::sqrt(5.0) - 1) / 2;
  for (int it = 0; it < 200 && hi - lo > 1e-16; ++it) {
    const double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
    if (ring_to_line(a, p1, p2) < ring_to_line(b, p1, p2)) {
      hi = b;
    } else {
      lo = a;
    }
  }
  const double phi = (lo + hi) / 2;
  return {kRing * std::cos(phi), kRing * std::sin(phi), 0.0};
}

struct Frame {
  Eigen::Matrix3d axes;  // rows: the cylinder's x, y, z in the torus frame
  Eigen::Vector3d centre;
  Eigen::Vector3d local(const Eigen::Vector3d& p) const { return axes * (p - centre); }
  Eigen::Vector3d torus(const Eigen::Vector3d& q) const { return axes.transpose() * q + centre; }
};

// The cylinder at ring point c: x towards the torus centre, y = -z, z = x cross y.
Frame frame_at(const Eigen::Vector3d& c) {
  Frame f;
  const Eigen::Vector3d x = -c.normalized(), y(0, 0, -1);
  f.axes.row(0) = x.transpose();
  f.axes.row(1) = y.transpose();
  f.axes.row(2) = x.cross(y).transpose();
  f.centre = c;
  return f;
}

struct BrutePath {
  double length;
  Eigen::Vector3d a, b;  // tangent points, cylinder frame
};

Eigen::Vector3d on_cylinder(double angle, double z) {
  return {kTube * std::cos(angle), kTube * std::sin(angle), z};
}

// The length of q1 -> A -> (helix) -> B -> q2 for A = (angle x[0], height x[1]) and
// B = (x[2], x[3]) on the cylinder of radius kTube about z, or infinity when a
// straight piece would cut through the cylinder (it must leave the surface outwards:
// (q - a) . a >= 0 in the cross-section, to rounding). The helix is the shortest curve on the
// surface between A and B that turns |x[2] - x[0]|.
double cylinder_path_length(const Eigen::Vector3d& q1, const Eigen::Vector3d& q2,
                            const std::array<double, 4>& x) {
  const auto outside = [](const Eigen::Vector3d& q, const Eigen::Vector3d& a) {
    return (q.head<2>() - a.head<2>()).dot(a.head<2>()) >= -1e-12;
  };
  const Eigen::Vector3d a = on_cylinder(x[0], x[1]), b = on_cylinder(x[2], x[3]);
  if (!outside(q1, a) || !outside(q2, b)) return std::numeric_limits<double>::infinity();
  const double turn = kTube * std::abs(x[2] - x[0]);
  return (q1 - a).norm() + std::sqrt(turn * turn + (x[3] - x[1]) * (x[3] - x[1])) +
         (b - q2).norm();
}

// The shortest such path with angles in (-pi, pi) (its arc does not pass the -x
// side's angle pi, so it goes round the side facing the torus centre): a grid over
// the four coordinates, then a shrinking pattern search.
BrutePath brute_cylinder_path(const Eigen::Vector3d& q1, const Eigen::Vector3d& q2) {
  const auto length = [&](const std::array<double, 4>& x) { return cylinder_path_length(q1, q2, x); };
  const double zlo = std::min(q1.z(), q2.z()), zhi = std::max(q1.z(), q2.z());
  constexpr int kAngles = 48, kHeights = 24;
  std::array<double, 4> best{};
  double least = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kAngles; ++i)
    for (int j = 0; j < kHeights; ++j)
      for (int k = 0; k < kAngles; ++k)
        for (int l = 0; l < kHeights; ++l) {
          const std::array<double, 4> x{-kPi + 2 * kPi * (i + 0.5) / kAngles,
                                        zlo + (zhi - zlo) * (j + 0.5) / kHeights,
                                        -kPi + 2 * kPi * (k + 0.5) / kAngles,
                                        zlo + (zhi - zlo) * (l + 0.5) / kHeights};
          const double v = length(x);
          if (v < least) least = v, best = x;
        }
  std::array<double, 4> step{2 * kPi / kAngles, (zhi - zlo) / kHeights, 2 * kPi / kAngles,
                             (zhi - zlo) / kHeights};
  while (step[0] > 1e-14 || step[1] > 1e-16) {
    // Each coordinate, and each pair together (the minimum lies in a valley across
    // the coordinates: moving both heights together barely changes the length).
    bool moved = false;
    for (int c = 0; c < 4; ++c) {
      for (int e = c; e < 4; ++e) {
        for (double sc : {+1.0, -1.0}) {
          for (double se : {+1.0, -1.0}) {
            if (e == c && se < 0) continue;
            std::array<double, 4> x = best;
            x[c] += sc * step[c];
            if (e != c) x[e] += se * step[e];
            const double v = length(x);
            if (v < least) least = v, best = x, moved = true;
          }
        }
      }
    }
    if (!moved)
      for (double& s : step) s *= 0.5;
  }
  return {least, on_cylinder(best[0], best[1]), on_cylinder(best[2], best[3])};
}

// Lines from outside the ring above it to inside below it, crossing z = 0 over the
// tube's inner half, so that they press on its side facing the centre; at three
// places round the ring and two slants.
struct Line {
  Eigen::Vector3d p1, p2;
};
std::vector<Line> pressing_lines() {
  std::vector<Line> lines;
  for (double phi : {0.3, 1.9, -2.4}) {
    const Eigen::Matrix3d turn = Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    lines.push_back({turn * Eigen::Vector3d(0.07, 0.004, 0.02), turn * Eigen::Vector3d(0.022, -0.006, -0.02)});
    lines.push_back({turn * Eigen::Vector3d(0.068, -0.008, 0.02), turn * Eigen::Vector3d(0.024, 0.01, -0.022)});
  }
  return lines;
}

TEST(WrapTorus, GeodesicMatchesABruteForceShortestPath) {
  int checked = 0;
  for (const Line& line : pressing_lines()) {
    const WrapSolution s = wrap::wrap_torus(torus(), line.p1, line.p2, CylinderTangents::Geodesic);
    ASSERT_EQ(s.code, WrapCode::Wrapped);
    ASSERT_GT(s.arc, 0.004) << "too short for the cylinder to be geodesic";
    const Frame frame = frame_at(brute_ring_point(line.p1, line.p2));
    const BrutePath brute = brute_cylinder_path(frame.local(line.p1), frame.local(line.p2));
    EXPECT_NEAR(s.wrapped_length(line.p1, line.p2), brute.length, 1e-11);
    // The length is flat at its minimum: the search pins it to 1e-11 m but the points
    // only to a few micrometres. The shape's own points are no longer than the best
    // the search found.
    EXPECT_NEAR((s.r1 - frame.torus(brute.a)).norm(), 0.0, 1e-5);
    EXPECT_NEAR((s.r2 - frame.torus(brute.b)).norm(), 0.0, 1e-5);
    const Eigen::Vector3d a = frame.local(s.r1), b = frame.local(s.r2);
    EXPECT_NEAR(std::hypot(a.x(), a.y()), kTube, 1e-9);
    EXPECT_NEAR(std::hypot(b.x(), b.y()), kTube, 1e-9);
    const double own = cylinder_path_length(
        frame.local(line.p1), frame.local(line.p2),
        {std::atan2(a.y(), a.x()), a.z(), std::atan2(b.y(), b.x()), b.z()});
    EXPECT_LE(own, brute.length + 1e-12);
    EXPECT_NEAR(own, s.wrapped_length(line.p1, line.p2), 1e-11);
    EXPECT_GT(s.wrapped_length(line.p1, line.p2), (line.p1 - line.p2).norm());
    // OpenSim's construction (what one-wrap paths use) is no shorter.
    const WrapSolution c =
        wrap::wrap_torus(torus(), line.p1, line.p2, CylinderTangents::Construction);
    ASSERT_TRUE(c.wraps());
    EXPECT_GE(c.wrapped_length(line.p1, line.p2), brute.length - 1e-15);
    EXPECT_LT(c.wrapped_length(line.p1, line.p2), brute.length + 1e-4);
    ++checked;
  }
  EXPECT_EQ(checked, 6);
}

TEST(WrapTorus, DerivativesMatchFiniteDifferences) {
  int i = 0;
  for (const Line& line : pressing_lines()) {
    for (CylinderTangents mode : {CylinderTangents::Geodesic, CylinderTangents::Construction}) {
      const auto call = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
        return wrap::wrap_torus(torus(), a, b, mode);
      };
      test::expect_derivatives_match(call, line.p1, line.p2, 1e-7, 1e-7,
                                     "line " + std::to_string(i));
    }
    ++i;
  }
}

// The cylinder turns with the nearest ring point, which moves with P1 and P2: the
// wrapped length's gradient is not just the two tangent lines' directions, even
// with a geodesic cylinder, so the torus is not stationary.
TEST(WrapTorus, IsNotStationaryBecauseTheCylinderMoves) {
  const Line line = pressing_lines()[1];
  const WrapSolution s = wrap::wrap_torus(torus(), line.p1, line.p2, CylinderTangents::Geodesic);
  ASSERT_TRUE(s.wraps());
  EXPECT_FALSE(s.stationary);
  const Eigen::Matrix<double, 1, 6> g = test::wrapped_length_gradient(s, line.p1, line.p2);
  Eigen::Matrix<double, 1, 6> envelope;
  envelope << (line.p1 - s.r1).normalized().transpose(), (line.p2 - s.r2).normalized().transpose();
  EXPECT_GT((g - envelope).norm(), 1e-6);
  // And the gradient is right: central differences of the length itself.
  const double h = 1e-7;
  for (int k = 0; k < 6; ++k) {
    Eigen::Vector3d a1 = line.p1, a2 = line.p2, b1 = line.p1, b2 = line.p2;
    (k < 3 ? a1[k] : a2[k - 3]) += h;
    (k < 3 ? b1[k] : b2[k - 3]) -= h;
    const double plus = wrap::wrap_torus(torus(), a1, a2, CylinderTangents::Geodesic).wrapped_length(a1, a2);
    const double minus = wrap::wrap_torus(torus(), b1, b2, CylinderTangents::Geodesic).wrapped_length(b1, b2);
    EXPECT_NEAR(g(k), (plus - minus) / (2 * h), 1e-7) << k;
  }
}

TEST(WrapTorus, QuadrantAndMissesAndInside) {
  // A line near the ring at 90 degrees (y > 0).
  const Eigen::Vector3d p1(0.004, 0.056, 0.03), p2(-0.006, 0.052, -0.035);
  EXPECT_TRUE(wrap::wrap_torus(torus({1, +1}), p1, p2, CylinderTangents::Geodesic).wraps());
  // Its nearest line points are on +y: a -y torus does not wrap it.
  EXPECT_EQ(wrap::wrap_torus(torus({1, -1}), p1, p2, CylinderTangents::Geodesic).code,
            WrapCode::NoWrap);
  // Through the hole clear of the tube: the inner cylinder is not touched.
  EXPECT_EQ(wrap::wrap_torus(torus(), {0.01, 0.0, 0.05}, {0.0, 0.01, -0.05},
                             CylinderTangents::Geodesic)
                .code,
            WrapCode::NoWrap);
  // An end inside the tube.
  EXPECT_EQ(wrap::wrap_torus(torus(), {0.05, 0.001, 0.002}, {0.04, 0.0, -0.06},
                             CylinderTangents::Geodesic)
                .code,
            WrapCode::Inside);
}

TEST(WrapTorus, ArcPointsFollowTheHelixOnTheInnerCylinder) {
  for (const Line& line : pressing_lines()) {
    const WrapSolution s = wrap::wrap_torus(torus(), line.p1, line.p2, CylinderTangents::Geodesic);
    ASSERT_TRUE(s.wraps());
    constexpr int kCount = 200;
    Eigen::Vector3d points[kCount];
    wrap::torus_arc_points(torus(), line.p1, line.p2, s, kCount, points);
    EXPECT_EQ(points[0], s.r1);
    EXPECT_EQ(points[kCount - 1], s.r2);
    const Frame frame = frame_at(brute_ring_point(line.p1, line.p2));
    double polyline = 0.0;
    for (int i = 0; i < kCount; ++i) {
      const Eigen::Vector3d q = frame.local(points[i]);
      EXPECT_NEAR(std::hypot(q.x(), q.y()), kTube, 1e-9);
      EXPECT_GT(q.x(), 0.0);  // the side facing the torus centre
      if (i > 0) polyline += (points[i] - points[i - 1]).norm();
    }
    EXPECT_NEAR(polyline, s.arc, 1e-7);
  }
}

}  // namespace
}  // namespace reconsim
