// The cylinder against independent constructions: derivatives against central
// differences, the geodesic against a brute-force minimisation of the unrolled
// length, the quadrant, inside and end rules against configurations whose answer is
// plain geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "reconsim/model/wrap/WrapShapes.h"

namespace reconsim::wrap {
namespace {

constexpr double kPi = 3.14159265358979323846;

WrapObject cylinder(double radius, double length, WrapQuadrant quadrant = {}) {
  WrapObject o;
  o.name = "cyl";
  o.shape = WrapShape::Cylinder;
  o.segment = 0;
  o.radius = radius;
  o.length = length;
  o.quadrant = quadrant;
  return o;
}

WrapQuadrant quadrant(int axis, int sign) {
  WrapQuadrant q;
  q.axis = axis;
  q.sign = sign;
  return q;
}

// Random segments that cross the cylinder (r = 0.02) somewhere along its length.
std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> crossing_segments(int count,
                                                                            unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(-kPi, kPi), far(0.04, 0.12), z(-0.05, 0.05),
      miss(-0.015, 0.015);
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> out;
  while (static_cast<int>(out.size()) < count) {
    const double a = angle(rng);
    const Eigen::Vector3d dir(std::cos(a), std::sin(a), 0);
    const Eigen::Vector3d side(-dir.y(), dir.x(), 0);
    const Eigen::Vector3d p1 = -far(rng) * dir + miss(rng) * side + Eigen::Vector3d(0, 0, z(rng));
    const Eigen::Vector3d p2 = far(rng) * dir + miss(rng) * side + Eigen::Vector3d(0, 0, z(rng));
    out.emplace_back(p1, p2);
  }
  return out;
}

// r1, r2 and the arc by central differences of the solution in each of the six inputs.
void expect_derivatives_match(const WrapObject& object, const Eigen::Vector3d& p1,
                              const Eigen::Vector3d& p2, CylinderTangents tangents,
                              int& checked) {
  const WrapSolution s = wrap_cylinder(object, p1, p2, tangents);
  if (!s.wraps()) return;
  const double h = 1e-7;
  for (int k = 0; k < 6; ++k) {
    Eigen::Vector3d a1 = p1, a2 = p2, b1 = p1, b2 = p2;
    (k < 3 ? a1 : a2)[k % 3] += h;
    (k < 3 ? b1 : b2)[k % 3] -= h;
    const WrapSolution plus = wrap_cylinder(object, a1, a2, tangents);
    const WrapSolution minus = wrap_cylinder(object, b1, b2, tangents);
    // Not across a discrete change (a tangent point sliding or not, the 4 mm rule).
    if (!plus.wraps() || !minus.wraps() || plus.stationary != minus.stationary ||
        std::abs((plus.r1 - minus.r1).norm() - (s.dr1.col(k) * 2 * h).norm()) > 1e-6) {
      continue;
    }
    const Eigen::Vector3d dr1 = (plus.r1 - minus.r1) / (2 * h);
    const Eigen::Vector3d dr2 = (plus.r2 - minus.r2) / (2 * h);
    const double darc = (plus.arc - minus.arc) / (2 * h);
    EXPECT_LT((dr1 - s.dr1.col(k)).cwiseAbs().maxCoeff(), 1e-6) << "dr1 input " << k;
    EXPECT_LT((dr2 - s.dr2.col(k)).cwiseAbs().maxCoeff(), 1e-6) << "dr2 input " << k;
    EXPECT_NEAR(darc, s.darc(0, k), 1e-6) << "darc input " << k;
    ++checked;
  }
}

TEST(WrapCylinder, DerivativesMatchCentralDifferencesInBothModes) {
  int checked = 0;
  for (CylinderTangents tangents : {CylinderTangents::Construction, CylinderTangents::Geodesic}) {
    for (const WrapQuadrant& q : {WrapQuadrant{}, quadrant(0, 1), quadrant(1, -1)}) {
      const WrapObject object = cylinder(0.02, 0.2, q);
      for (const auto& [p1, p2] : crossing_segments(40, 7)) {
        expect_derivatives_match(object, p1, p2, tangents, checked);
      }
    }
  }
  EXPECT_GT(checked, 800);
}

// The length of P1 -> (z1 on the first tangent line) -> helix -> (z2) -> P2 with the
// tangent points' places round the axis fixed: minimised over z1, z2 by Newton on
// the exact gradient, from the construction's heights.
double shortest_over_heights(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                             const WrapSolution& s, double radius, double& z1, double& z2) {
  const double s1 = std::sqrt(p1.head<2>().squaredNorm() - radius * radius);
  const double s2 = std::sqrt(p2.head<2>().squaredNorm() - radius * radius);
  double theta = std::acos(std::clamp(
      s.r1.head<2>().normalized().dot(s.r2.head<2>().normalized()), -1.0, 1.0));
  if (s.far_side) theta = 2 * kPi - theta;
  const double c = radius * theta;
  auto length = [&](double a, double b) {
    return std::hypot(s1, a - p1.z()) + std::hypot(c, b - a) + std::hypot(s2, p2.z() - b);
  };
  for (int it = 0; it < 100; ++it) {
    // Gradient and Hessian of the three hypotenuses.
    const double e1 = std::hypot(s1, z1 - p1.z()), e2 = std::hypot(c, z2 - z1),
                 e3 = std::hypot(s2, p2.z() - z2);
    const double g1 = (z1 - p1.z()) / e1 - (z2 - z1) / e2;
    const double g2 = (z2 - z1) / e2 - (p2.z() - z2) / e3;
    const double k1 = s1 * s1 / (e1 * e1 * e1), k2 = c * c / (e2 * e2 * e2),
                 k3 = s2 * s2 / (e3 * e3 * e3);
    const double h11 = k1 + k2, h12 = -k2, h22 = k2 + k3;
    const double det = h11 * h22 - h12 * h12;
    z1 -= (h22 * g1 - h12 * g2) / det;
    z2 -= (h11 * g2 - h12 * g1) / det;
  }
  return length(z1, z2);
}

TEST(WrapCylinder, TheGeodesicIsTheShortestPathAndNeverLongerThanTheConstruction) {
  const WrapObject object = cylinder(0.02, 10.0);
  int checked = 0;
  double largest_saving = 0;
  for (const auto& [p1, p2] : crossing_segments(200, 11)) {
    const WrapSolution built = wrap_cylinder(object, p1, p2, CylinderTangents::Construction);
    const WrapSolution geo = wrap_cylinder(object, p1, p2, CylinderTangents::Geodesic);
    ASSERT_EQ(built.code, geo.code);
    if (!geo.wraps() || !geo.stationary) continue;
    const double l_built = built.wrapped_length(p1, p2), l_geo = geo.wrapped_length(p1, p2);
    EXPECT_LE(l_geo, l_built + 1e-15);
    largest_saving = std::max(largest_saving, l_built - l_geo);
    double z1 = built.r1.z(), z2 = built.r2.z();
    const double shortest = shortest_over_heights(p1, p2, geo, object.radius, z1, z2);
    EXPECT_NEAR(l_geo, shortest, 1e-14);
    EXPECT_NEAR(geo.r1.z(), z1, 1e-10);
    EXPECT_NEAR(geo.r2.z(), z2, 1e-10);
    // Stationary: the gradient of the wrapped length is the two tangent lines'.
    Eigen::Matrix<double, 1, 6> grad;
    const Eigen::Vector3d u1 = (p1 - geo.r1).normalized(), u2 = (geo.r2 - p2).normalized();
    grad << u1.transpose(), -u2.transpose();
    grad += -u1.transpose() * geo.dr1 + u2.transpose() * geo.dr2 + geo.darc;
    Eigen::Matrix<double, 1, 6> tangent_lines;
    tangent_lines << u1.transpose(), -u2.transpose();
    EXPECT_LT((grad - tangent_lines).cwiseAbs().maxCoeff(), 1e-9);
    // On the surface.
    EXPECT_NEAR(geo.r1.head<2>().norm(), object.radius, 1e-15);
    EXPECT_NEAR(geo.r2.head<2>().norm(), object.radius, 1e-15);
    ++checked;
  }
  EXPECT_GT(checked, 150);
  EXPECT_GT(largest_saving, 1e-6) << "the construction is not the shortest path";
}

TEST(WrapCylinder, AStraightCrossingWrapsMandatorilyWithTheExactTangentsInItsPlane) {
  // A segment in the plane z = 0 through the axis: the path is symmetric, the tangent
  // points are the circle's, and the arc is r (pi - 2 acos(r/d)).
  const WrapObject object = cylinder(0.02, 0.1);
  const double d = 0.05;
  const Eigen::Vector3d p1(-d, 0, 0), p2(d, 0, 0);
  for (CylinderTangents tangents : {CylinderTangents::Construction, CylinderTangents::Geodesic}) {
    const WrapSolution s = wrap_cylinder(object, p1, p2, tangents);
    ASSERT_EQ(s.code, WrapCode::Mandatory);
    EXPECT_NEAR(s.arc, 0.02 * (kPi - 2 * std::acos(0.02 / d)), 1e-15);
    EXPECT_NEAR(s.r1.z(), 0, 1e-15);
    EXPECT_NEAR((s.r1 - p1).norm(), std::sqrt(d * d - 0.02 * 0.02), 1e-15);
    EXPECT_NEAR(std::abs(s.r1.y()), std::abs(s.r2.y()), 1e-15);
    EXPECT_GT(s.r1.y() * s.r2.y(), 0) << "both on the same side";
  }
}

TEST(WrapCylinder, AMissedCylinderDoesNotWrapUnlessTheQuadrantSendsThePathRound) {
  // The line x = -0.05 passes clear of the cylinder (r = 0.01) on its -x side.
  const Eigen::Vector3d p1(-0.05, 0.03, 0), p2(-0.05, -0.03, 0);
  EXPECT_EQ(wrap_cylinder(cylinder(0.01, 0.1), p1, p2, CylinderTangents::Construction).code,
            WrapCode::NoWrap);
  // Allowed only on -x: the straight line is already there.
  EXPECT_EQ(wrap_cylinder(cylinder(0.01, 0.1, quadrant(0, -1)), p1, p2,
                          CylinderTangents::Construction)
                .code,
            WrapCode::NoWrap);
  // Allowed only on +x: the path must go round the far side, a candidate (Wrapped).
  const WrapObject plus_x = cylinder(0.01, 0.1, quadrant(0, 1));
  const WrapSolution s = wrap_cylinder(plus_x, p1, p2, CylinderTangents::Construction);
  ASSERT_EQ(s.code, WrapCode::Wrapped);
  // The exact arc: round +x between the tangent points seen from each end.
  const double d = std::hypot(0.05, 0.03);
  const double to_tangent = std::acos(0.01 / d);  // from the end's radial direction
  const double a1 = std::atan2(0.03, -0.05) - to_tangent;
  const double a2 = std::atan2(-0.03, -0.05) + to_tangent;
  EXPECT_NEAR(s.arc, 0.01 * std::abs(a1 - a2), 1e-12);
  Eigen::Vector3d arc[9];
  wrap_arc_points(plus_x, WrapMethod::Hybrid, p1, p2, s, 9, arc);
  EXPECT_GT(arc[4].x(), 0) << "the helix goes round the allowed side";
  EXPECT_NEAR(arc[4].head<2>().norm(), 0.01, 1e-15);
  EXPECT_EQ(arc[0], s.r1);
  EXPECT_EQ(arc[8], s.r2);
}

TEST(WrapCylinder, AConstrainedCrossingWithAnEndOnTheAllowedSideIsMandatory) {
  const Eigen::Vector3d p1(0.05, 0.01, 0), p2(-0.05, 0.0, 0.01);
  const WrapSolution s =
      wrap_cylinder(cylinder(0.02, 0.1, quadrant(1, 1)), p1, p2, CylinderTangents::Construction);
  ASSERT_EQ(s.code, WrapCode::Mandatory);
  EXPECT_GT(s.r1.y(), 0);
  EXPECT_GT(s.r2.y(), 0);
  // The same segment constrained to -y goes round below.
  const WrapSolution below = wrap_cylinder(cylinder(0.02, 0.1, quadrant(1, -1)), p1, p2,
                                           CylinderTangents::Construction);
  ASSERT_TRUE(below.wraps());
  EXPECT_LT(below.r1.y(), 0);
  EXPECT_LT(below.r2.y(), 0);
}

TEST(WrapCylinder, AnEndWithinTheRadiusOfTheInfiniteAxisIsInsideEvenBeyondTheEnds) {
  const WrapObject object = cylinder(0.02, 0.1);
  EXPECT_EQ(wrap_cylinder(object, {0.01, 0, 0}, {0.1, 0, 0}, CylinderTangents::Construction).code,
            WrapCode::Inside);
  EXPECT_EQ(wrap_cylinder(object, {-0.1, 0, 1.0}, {0.0, 0.019, 1.0}, CylinderTangents::Geodesic)
                .code,
            WrapCode::Inside);
}

TEST(WrapCylinder, AFiniteCylinderIsDroppedOnlyWhenBothTangentPointsAreBeyondItsEnds) {
  const WrapObject object = cylinder(0.02, 0.1);
  // Crossing at z = 0.2, far beyond the end at 0.05: no wrap.
  EXPECT_EQ(wrap_cylinder(object, {-0.05, 0.001, 0.2}, {0.05, 0, 0.2},
                          CylinderTangents::Construction)
                .code,
            WrapCode::NoWrap);
  // Rising through the end: one tangent point inside, one beyond: it wraps.
  const WrapSolution s = wrap_cylinder(object, {-0.05, 0.001, 0.0}, {0.05, 0, 0.09},
                                       CylinderTangents::Construction);
  ASSERT_EQ(s.code, WrapCode::Mandatory);
  EXPECT_TRUE((std::abs(s.r1.z()) <= 0.05) != (std::abs(s.r2.z()) <= 0.05));
}

TEST(WrapCylinder, TheGeodesicKeepsTheConstructionForArcsUnderFourMillimetres) {
  // A line that just grazes the cylinder: a short arc.
  const WrapObject object = cylinder(0.02, 0.1);
  const Eigen::Vector3d p1(-0.06, 0.0195, -0.01), p2(0.06, 0.0195, 0.02);
  const WrapSolution built = wrap_cylinder(object, p1, p2, CylinderTangents::Construction);
  const WrapSolution geo = wrap_cylinder(object, p1, p2, CylinderTangents::Geodesic);
  ASSERT_TRUE(built.wraps());
  ASSERT_LT(built.arc, 0.004);
  EXPECT_FALSE(geo.stationary);
  EXPECT_EQ(geo.arc, built.arc);
  EXPECT_EQ(geo.r1, built.r1);
}

TEST(WrapCylinder, TheHelixPointsLieOnTheSurfaceAndTheirChordsApproachTheArc) {
  const WrapObject object = cylinder(0.02, 0.2);
  int checked = 0;
  for (const auto& [p1, p2] : crossing_segments(30, 5)) {
    for (CylinderTangents tangents : {CylinderTangents::Construction, CylinderTangents::Geodesic}) {
      const WrapSolution s = wrap_cylinder(object, p1, p2, tangents);
      if (!s.wraps()) continue;
      std::vector<Eigen::Vector3d> points(400);
      wrap_arc_points(object, WrapMethod::Hybrid, p1, p2, s, 400, points.data());
      double chords = 0;
      for (int i = 0; i + 1 < 400; ++i) chords += (points[i + 1] - points[i]).norm();
      for (const Eigen::Vector3d& x : points) EXPECT_NEAR(x.head<2>().norm(), 0.02, 1e-12);
      EXPECT_NEAR(chords, s.arc, 1e-7);
      EXPECT_LE(chords, s.arc + 1e-15);
      ++checked;
    }
  }
  EXPECT_GT(checked, 30);
}

}  // namespace
}  // namespace reconsim::wrap
