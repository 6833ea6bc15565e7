// The ellipsoid against OpenSim 4.6's own lengths of arm26's BIClong (its one wrap,
// BIClonghh, quadrant -y, hybrid, on the segment between path points 2 and 3), and
// against what its construction must be whatever the heuristics choose: tangent
// points on the surface, in the wrapping plane, with the lines from P1 and P2
// touching it there; a sphere-shaped ellipsoid gives the sphere's geodesic; the
// derivatives match finite differences.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "WrapShapeChecks.h"
#include "common/TestPaths.h"
#include "reconsim/io/OsimReader.h"
#include "reconsim/model/Kinematics.h"
#include "reconsim/model/MusclePath.h"
#include "reconsim/model/Wrap.h"
#include "reconsim/model/wrap/ShapeArcs.h"
#include "reconsim/model/wrap/WrapShapes.h"

namespace reconsim {
namespace {

using wrap::WrapCode;
using wrap::WrapSolution;

constexpr double kPi = 3.14159265358979323846;

WrapObject ellipsoid(const Eigen::Vector3d& dims, WrapQuadrant quadrant = {}) {
  WrapObject o;
  o.name = "egg";
  o.shape = WrapShape::Ellipsoid;
  o.dimensions = dims;
  o.quadrant = quadrant;
  return o;
}

double level(const Eigen::Vector3d& dims, const Eigen::Vector3d& p) {
  return p.cwiseQuotient(dims).squaredNorm() - 1.0;
}

// r on the surface, the lines from P1 and P2 touching it at r1 and r2 (the normal
// there is perpendicular to them), and P1, P2, r1, r2 in one plane.
void expect_plane_tangents(const Eigen::Vector3d& dims, const Eigen::Vector3d& p1,
                           const Eigen::Vector3d& p2, const WrapSolution& s) {
  EXPECT_NEAR(level(dims, s.r1), 0.0, 1e-12);
  EXPECT_NEAR(level(dims, s.r2), 0.0, 1e-12);
  const Eigen::Vector3d g1 = s.r1.cwiseQuotient(dims.cwiseProduct(dims)).normalized();
  const Eigen::Vector3d g2 = s.r2.cwiseQuotient(dims.cwiseProduct(dims)).normalized();
  EXPECT_NEAR(g1.dot((p1 - s.r1).normalized()), 0.0, 1e-10);
  EXPECT_NEAR(g2.dot((p2 - s.r2).normalized()), 0.0, 1e-10);
  const Eigen::Vector3d n = (p1 - p2).cross(p1 - s.r1).normalized();
  EXPECT_NEAR(n.dot(s.r2 - p1), 0.0, 1e-12);
}

std::string shared_file(const std::string& relative) {
  return test::shared_data_dir() + "/" + relative;
}

// OpenSim's BIClong lengths at the poses where BIClonghh is its only active wrap, and
// its moment arms (the slope of OpenSim's own length) through the shape's gradient.
TEST(WrapEllipsoid, Arm26BicepsLongHeadMatchesOpenSim) {
  const std::string model_path = shared_file("opensim-models/arm26.osim");
  const std::string ref_path = shared_file("opensim-ref/arm26_public.json");
  if (!std::filesystem::exists(model_path) || !std::filesystem::exists(ref_path))
    GTEST_SKIP() << "OpenSim's arm26 and its reference values are not in " << test::shared_data_dir();
  const LoadedModel loaded = read_osim(model_path);
  const Model& model = loaded.model;
  std::ifstream in(ref_path);
  const nlohmann::json ref = nlohmann::json::parse(in);

  const int muscle = model.find_muscle("BIClong");
  const int object_index = model.find_wrap_object("BIClonghh");
  ASSERT_GE(muscle, 0);
  ASSERT_GE(object_index, 0);
  const WrapObject& object = model.wrap_objects[object_index];
  // The reader's object is the one OpenSim evaluated.
  const nlohmann::json& props = ref["wrap_objects"]["BIClonghh"]["properties"];
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(object.dimensions[i], props["dimensions"][i].get<double>());
    EXPECT_EQ(object.translation[i], props["translation"][i].get<double>());
    EXPECT_EQ(object.xyz_body_rotation[i], props["xyz_body_rotation"][i].get<double>());
  }
  EXPECT_EQ(object.shape, WrapShape::Ellipsoid);
  EXPECT_EQ(to_string(object.quadrant), "-y");
  const Muscle& m = model.muscles[muscle];
  ASSERT_EQ(m.wraps.size(), 1u);
  ASSERT_EQ(m.wraps[0].first, 2);
  ASSERT_EQ(m.wraps[0].last, 3);
  const int first = m.wraps[0].first - 1;  // the segment from point 2 to point 3
  const Eigen::Matrix3d rotation = wrap::wrap_rotation(object);

  int compared = 0, inside = 0;
  double worst = 0.0, worst_arm = 0.0, worst_self = 0.0;
  int self_checked = 0;
  for (const auto& pose : ref["poses"]) {
    const auto& values = pose["muscles"]["BIClong"];
    const auto active = values["active_wraps"].get<std::vector<std::string>>();
    State state(model);
    for (const auto& [name, q] : pose["q"].items()) {
      const int c = model.find_coordinate(name);
      ASSERT_GE(c, 0) << name;
      state.q[c] = q.get<double>();
    }
    update_kinematics(model, state);
    // The straight path, then the wrapped segment in place of its straight piece.
    double length = 0.0;
    std::vector<Eigen::Vector3d> points;
    for (const PathPoint& p : m.points) points.push_back(point_in_root(model, p, state));
    for (size_t i = 0; i + 1 < points.size(); ++i) length += (points[i + 1] - points[i]).norm();
    const RigidTransform& body = state.segment_to_root[object.segment];
    const auto to_wrap = [&](const Eigen::Vector3d& x) -> Eigen::Vector3d {
      return rotation.transpose() * (body.inverse().apply(x) - object.translation);
    };
    const Eigen::Vector3d p1 = to_wrap(points[first]), p2 = to_wrap(points[first + 1]);
    const WrapSolution s = wrap::wrap_ellipsoid(object, m.wraps[0].method, p1, p2);
    if (active.empty()) {
      EXPECT_FALSE(s.wraps()) << "pose " << pose["index"];
      inside += s.code == WrapCode::Inside;
      continue;
    }
    ASSERT_EQ(active, std::vector<std::string>{"BIClonghh"});
    ASSERT_TRUE(s.wraps()) << "pose " << pose["index"];
    EXPECT_EQ(s.code, WrapCode::Mandatory);
    length += s.wrapped_length(p1, p2) - (p2 - p1).norm();
    const double expected = values["length"].get<double>();
    EXPECT_NEAR(length, expected, 1e-5) << "pose " << pose["index"];
    worst = std::max(worst, std::abs(length - expected));
    expect_plane_tangents(object.dimensions, p1, p2, s);

    // The moment arm -dL/dq with the wrap's part from the shape's exact gradient:
    // L = (straight path) - |P1 - P2| + L_w(P1, P2), and only the points' motion
    // (smooth kinematics) by central differences. Against OpenSim's slope of its own
    // length (moment_arm_fd): the issue allows 1e-4 m for an ellipsoid; they agree to
    // 5e-7 m (OpenSim's tangent points stop short of exact), so ask for 5e-6 m.
    const Eigen::Matrix<double, 1, 6> grad = test::wrapped_length_gradient(s, p1, p2);
    for (const auto& [name, expected_arm] : values["moment_arm_fd"].items()) {
      const int c = model.find_coordinate(name);
      const double h = 1e-6;
      State moved = state;
      double straight[2], total[2];
      int pieces[2];
      Eigen::Vector3d ends[2][2];
      for (int side = 0; side < 2; ++side) {
        moved.q[c] = state.q[c] + (side == 0 ? h : -h);
        update_kinematics(model, moved);
        std::vector<Eigen::Vector3d> at;
        for (const PathPoint& p : m.points) at.push_back(point_in_root(model, p, moved));
        double sum = 0.0;
        for (size_t i = 0; i + 1 < at.size(); ++i) sum += (at[i + 1] - at[i]).norm();
        const RigidTransform& b = moved.segment_to_root[object.segment];
        for (int e = 0; e < 2; ++e)
          ends[side][e] = rotation.transpose() * (b.inverse().apply(at[first + e]) - object.translation);
        straight[side] = sum - (ends[side][1] - ends[side][0]).norm();
        const WrapSolution w = wrap::wrap_ellipsoid(object, m.wraps[0].method, ends[side][0], ends[side][1]);
        total[side] = straight[side] + w.wrapped_length(ends[side][0], ends[side][1]);
        pieces[side] = w.pieces;
      }
      Eigen::Matrix<double, 6, 1> dp;
      dp << (ends[0][0] - ends[1][0]) / (2 * h), (ends[0][1] - ends[1][1]) / (2 * h);
      const double slope = (straight[0] - straight[1]) / (2 * h) + grad * dp;
      EXPECT_NEAR(-slope, expected_arm.get<double>(), 5e-6) << "pose " << pose["index"] << " " << name;
      worst_arm = std::max(worst_arm, std::abs(-slope - expected_arm.get<double>()));
      // And the slope of ReconSim's own length, where the stencil keeps the number of
      // chords (a change of it is a step of ~1e-8 m, which a difference of 2e-6 rad
      // would turn into a slope error of ~1e-2).
      if (pieces[0] == s.pieces && pieces[1] == s.pieces) {
        EXPECT_NEAR(slope, (total[0] - total[1]) / (2 * h), 1e-7) << "pose " << pose["index"] << " " << name;
        worst_self = std::max(worst_self, std::abs(slope - (total[0] - total[1]) / (2 * h)));
        ++self_checked;
      }
    }
    ++compared;
  }
  EXPECT_EQ(compared, 27);
  EXPECT_EQ(inside, 13);  // the others start inside the ellipsoid
  std::printf(
      "BIClong over BIClonghh: %d poses, largest |L - L_OpenSim| = %.3g m, largest |r - "
      "r_OpenSim_fd| = %.3g m; against its own length's slope, %d stencils, largest %.3g m\n",
      compared, worst, worst_arm, self_checked, worst_self);
  EXPECT_GT(self_checked, 40);
}

// A ball-shaped ellipsoid: every method's plane holds the centre, so its section is
// the great circle, its tangent points are the sphere's, and its arc the chord sum
// of that circle (shorter than the arc by ~ c^3 / (24 R^2) per chord of length c).
TEST(WrapEllipsoid, BallShapedIsTheSphereGeodesic) {
  const double r = 0.02;
  WrapObject ball;
  ball.shape = WrapShape::Sphere;
  ball.radius = r;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> dist(0.025, 0.08);
  std::normal_distribution<double> dir(0.0, 1.0);
  int checked = 0;
  for (WrapMethod method : {WrapMethod::Hybrid, WrapMethod::Midpoint, WrapMethod::Axial}) {
    for (int n = 0; n < 60;) {
      const Eigen::Vector3d p1 = Eigen::Vector3d(dir(rng), dir(rng), dir(rng)).normalized() * dist(rng);
      const Eigen::Vector3d p2 = Eigen::Vector3d(dir(rng), dir(rng), dir(rng)).normalized() * dist(rng);
      const WrapSolution sphere = wrap::wrap_sphere(ball, p1, p2);
      if (!sphere.wraps() || sphere.arc < 0.004) continue;
      const WrapSolution s = wrap::wrap_ellipsoid(ellipsoid(Eigen::Vector3d::Constant(r)), method, p1, p2);
      ASSERT_TRUE(s.wraps());
      EXPECT_NEAR((s.r1 - sphere.r1).norm(), 0.0, 1e-11);
      EXPECT_NEAR((s.r2 - sphere.r2).norm(), 0.0, 1e-11);
      EXPECT_GT(s.pieces, 1);
      const double chord = sphere.arc / s.pieces * 1.5;  // the rays' unequal steps
      EXPECT_LT(s.arc, sphere.arc);
      EXPECT_GT(s.arc, sphere.arc - s.pieces * chord * chord * chord / (24 * r * r));
      ++n, ++checked;
    }
  }
  EXPECT_EQ(checked, 180);
}

TEST(WrapEllipsoid, InsideAndMissingSegmentsDoNotWrap) {
  const WrapObject egg = ellipsoid({0.03, 0.02, 0.01});
  for (WrapMethod method : {WrapMethod::Hybrid, WrapMethod::Midpoint, WrapMethod::Axial}) {
    EXPECT_EQ(wrap::wrap_ellipsoid(egg, method, {0.01, 0, 0}, {0, 0.1, 0}).code, WrapCode::Inside);
    EXPECT_EQ(wrap::wrap_ellipsoid(egg, method, {-0.1, 0.03, 0}, {0.1, 0.03, 0}).code,
              WrapCode::NoWrap);
    // Crossing only beyond the segment's end.
    EXPECT_EQ(wrap::wrap_ellipsoid(egg, method, {0.05, 0.001, 0}, {0.2, 0.01, 0}).code,
              WrapCode::NoWrap);
    // Just inside within OpenSim's tolerance counts as outside: a wrap from the surface.
    const Eigen::Vector3d on(0.0, 0.0, 0.01 * (1 - 1e-6));
    const WrapSolution s = wrap::wrap_ellipsoid(egg, method, on, {0.0, 0.005, -0.05});
    EXPECT_NE(s.code, WrapCode::Inside);
  }
}

// The quadrant keeps the path on its side, the arc drawn there too, whichever
// method chose the plane; where the free path is on the other side, the
// constrained one is longer.
TEST(WrapEllipsoid, QuadrantKeepsThePathOnItsSide) {
  const Eigen::Vector3d dims(0.035, 0.02, 0.02);
  const Eigen::Vector3d p1(-0.06, 0.004, 0.002), p2(0.05, 0.006, -0.003);
  for (WrapMethod method : {WrapMethod::Hybrid, WrapMethod::Midpoint, WrapMethod::Axial}) {
    const WrapSolution free = wrap::wrap_ellipsoid(ellipsoid(dims), method, p1, p2);
    ASSERT_TRUE(free.wraps());
    EXPECT_GT(free.r1.y() + free.r2.y(), 0.0);
    const WrapObject under = ellipsoid(dims, {1, -1});
    const WrapSolution s = wrap::wrap_ellipsoid(under, method, p1, p2);
    ASSERT_EQ(s.code, WrapCode::Mandatory);
    EXPECT_LT(s.r1.y(), 0.0) << to_string(method);
    EXPECT_LT(s.r2.y(), 0.0) << to_string(method);
    EXPECT_GT(s.wrapped_length(p1, p2), free.wrapped_length(p1, p2));
    expect_plane_tangents(dims, p1, p2, s);
    Eigen::Vector3d points[50];
    wrap::ellipsoid_arc_points(under, method, p1, p2, s, 50, points);
    for (const Eigen::Vector3d& q : points) {
      EXPECT_NEAR(level(dims, q), 0.0, 1e-12);
      EXPECT_LT(q.y(), 1e-12);
    }
  }
}

// The chords along the drawn arc add up to the solution's arc when the points are
// OpenSim's own chord ends, and to a little more with finer points (the chord sum is
// shorter than the curve).
TEST(WrapEllipsoid, ArcPointsAreOnTheSectionFromR1ToR2) {
  const Eigen::Vector3d dims(0.025, 0.02, 0.015);
  const WrapObject egg = ellipsoid(dims);
  const Eigen::Vector3d p1(-0.05, 0.01, 0.004), p2(0.045, 0.003, -0.006);
  const WrapSolution s = wrap::wrap_ellipsoid(egg, WrapMethod::Hybrid, p1, p2);
  ASSERT_TRUE(s.wraps());
  ASSERT_GE(s.pieces, 2);
  std::vector<Eigen::Vector3d> coarse(s.pieces + 1), fine(40 * s.pieces + 1);
  wrap::ellipsoid_arc_points(egg, WrapMethod::Hybrid, p1, p2, s, int(coarse.size()), coarse.data());
  wrap::ellipsoid_arc_points(egg, WrapMethod::Hybrid, p1, p2, s, int(fine.size()), fine.data());
  EXPECT_EQ(coarse.front(), s.r1);
  EXPECT_EQ(coarse.back(), s.r2);
  double sum = 0.0, fine_sum = 0.0;
  for (size_t i = 1; i < coarse.size(); ++i) sum += (coarse[i] - coarse[i - 1]).norm();
  for (size_t i = 1; i < fine.size(); ++i) fine_sum += (fine[i] - fine[i - 1]).norm();
  EXPECT_NEAR(sum, s.arc, 1e-14);
  EXPECT_GT(fine_sum, s.arc);
  EXPECT_LT(fine_sum, s.arc + 1e-4 * s.arc);
  const Eigen::Vector3d n = (p1 - p2).cross(p1 - s.r1).normalized();
  for (const Eigen::Vector3d& q : fine) {
    EXPECT_NEAR(level(dims, q), 0.0, 1e-12);
    EXPECT_NEAR(n.dot(q - p1), 0.0, 1e-12);
  }
}

// Derivatives of r1, r2 and the chord-sum arc against central differences, for
// each method, with and without a quadrant (the stencil must not change the
// number of chords; the check says so if it does).
TEST(WrapEllipsoid, DerivativesMatchFiniteDifferences) {
  struct Case {
    Eigen::Vector3d dims;
    WrapQuadrant quadrant;
    Eigen::Vector3d p1, p2;
  };
  const Case cases[] = {
      {{0.025, 0.02, 0.02}, {}, {-0.05, 0.012, 0.004}, {0.045, 0.004, -0.006}},
      {{0.035, 0.02, 0.02}, {1, -1}, {-0.06, 0.004, 0.002}, {0.05, 0.006, -0.003}},
      {{0.025, 0.02, 0.015}, {2, +1}, {0.004, -0.05, -0.003}, {0.01, 0.045, 0.001}},
      {{0.03, 0.015, 0.02}, {}, {-0.021, -0.028, 0.032}, {0.03, 0.02, -0.02}},
      // arm26's BIClong over BIClonghh at a pose of the reference data: hybrid blends
      // Frans' point with the fan's and the quadrant flips c1 by the fan's weight.
      {{0.025, 0.02, 0.02}, {1, -1}, {0.00485725, 0.02877447, 0.01594435}, {-0.00317657, -0.01942309, -0.01223152}},
  };
  int i = 0;
  for (const Case& c : cases) {
    for (WrapMethod method : {WrapMethod::Hybrid, WrapMethod::Midpoint, WrapMethod::Axial}) {
      const WrapObject egg = ellipsoid(c.dims, c.quadrant);
      const auto call = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
        return wrap::wrap_ellipsoid(egg, method, a, b);
      };
      test::expect_derivatives_match(call, c.p1, c.p2, 1e-7, 2e-8,
                                     "case " + std::to_string(i) + " " + to_string(method));
    }
    ++i;
  }
}

}  // namespace
}  // namespace reconsim
