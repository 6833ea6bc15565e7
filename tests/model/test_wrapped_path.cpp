// The wrapped path on small models built in code: its length against the shapes'
// own answers, its analytic moment arms against central differences of that length
// (one non-stationary construction, two geodesics meeting), exact zeros about the
// coordinates it does not cross, the range rule, the consistent multi-wrap
// solution, drawing and contacts, and no allocation per pose.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "model/AllocationCounter.h"
#include "reconsim/model/Kinematics.h"
#include "reconsim/model/Model.h"
#include "reconsim/model/MusclePath.h"
#include "reconsim/model/WrapPath.h"
#include "reconsim/model/wrap/WrapShapes.h"
#include "reconsim/model/wrap/WrappedPath.h"

namespace reconsim {
namespace {

constexpr double kPi = 3.14159265358979323846;

Coordinate make_coordinate(const char* name, double min, double max) {
  Coordinate c;
  c.name = name;
  c.kind = CoordinateKind::Rotational;
  c.range_min = min;
  c.range_max = max;
  return c;
}

// A pin about z through `center` (in the parent's frame) turned by coordinate q.
Joint pin(const char* name, int parent, int child, int q, const Eigen::Vector3d& center) {
  Joint joint;
  joint.name = name;
  joint.parent = parent;
  joint.child = child;
  for (int i = 0; i < 3; ++i) joint.dofs[kTx + i].terms = {DofTerm::make_constant(center[i])};
  joint.axes = {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()};
  joint.dofs[kR1].terms = {DofTerm::make_function(0, q)};
  joint.dofs[kR2].terms = {DofTerm::make_constant(0.0)};
  joint.dofs[kR3].terms = {DofTerm::make_constant(0.0)};
  return joint;
}

WrapObject make_cylinder(const char* name, int segment, const Eigen::Vector3d& at, double radius,
                         const Eigen::Vector3d& rotation = Eigen::Vector3d::Zero()) {
  WrapObject o;
  o.name = name;
  o.shape = WrapShape::Cylinder;
  o.segment = segment;
  o.translation = at;
  o.xyz_body_rotation = rotation;
  o.radius = radius;
  o.length = 0.2;
  return o;
}

PathPoint point(int segment, const Eigen::Vector3d& x) {
  PathPoint p;
  p.segment = segment;
  p.position = x;
  return p;
}

// Thigh (root) - shank (pin q_knee at the knee) - foot (pin q_ankle), and an arm
// off the thigh (pin q_other) that no muscle crosses. A cylinder at the knee on the
// thigh, slightly tilted, and one at the ankle on the shank.
Model leg_model() {
  Model model;
  model.segments = {{"thigh", {}}, {"shank", {}}, {"foot", {}}, {"arm", {}}};
  model.coordinates = {make_coordinate("knee", -2.5, 0.5), make_coordinate("ankle", -1.0, 1.0),
                       make_coordinate("other", -1.0, 1.0)};
  model.functions.push_back(
      {"identity", ScalarFunction(FunctionKind::Linear, {-10.0, 10.0}, {-10.0, 10.0})});
  model.joints = {pin("knee", 0, 1, 0, {0, -0.4, 0}), pin("ankle", 1, 2, 1, {0, -0.4, 0}),
                  pin("other", 0, 3, 2, {0.1, 0.1, 0})};
  model.wrap_objects = {make_cylinder("knee_cyl", 0, {0, -0.4, 0}, 0.04, {0.05, -0.04, 0.0}),
                        make_cylinder("ankle_cyl", 1, {0, -0.4, 0}, 0.03, {0.0, 0.03, 0.1})};
  // Over the front of the knee (one wrap: OpenSim's construction).
  Muscle knee;
  knee.name = "knee_extensor";
  knee.points = {point(0, {0.05, -0.1, 0.01}), point(0, {0.05, -0.3, 0.0}),
                 point(1, {0.05, -0.1, -0.01})};
  knee.wraps = {MuscleWrap{0, WrapMethod::Hybrid, -1, -1}};
  // Behind the knee and the ankle (two wraps: geodesics, iterated together).
  Muscle both;
  both.name = "calf";
  both.points = {point(0, {-0.045, -0.32, 0.01}), point(2, {-0.02, -0.06, 0.0})};
  both.wraps = {MuscleWrap{0, WrapMethod::Hybrid, -1, -1}, MuscleWrap{1, WrapMethod::Hybrid, -1, -1}};
  // Through the knee, the wrap allowed only between its points 2 and 3.
  Muscle ranged;
  ranged.name = "ranged";
  ranged.points = {point(0, {0.05, -0.1, 0.0}), point(0, {0.05, -0.3, 0.0}),
                   point(1, {0.05, -0.1, 0.0})};
  ranged.wraps = {MuscleWrap{0, WrapMethod::Hybrid, 2, 3}};
  model.muscles = {knee, both, ranged};
  return model;
}

State pose(const Model& model, double knee, double ankle, double other = 0.3) {
  State state(model);
  state.q = {knee, ankle, other};
  update_kinematics(model, state);
  update_velocities(model, state);
  return state;
}

double length_at(const Model& model, int muscle, const State& base, int c, double dq) {
  State s = base;
  s.q[c] += dq;
  update_kinematics(model, s);
  return muscle_tendon_length(model, muscle, s);
}

// Which wraps touch and on which segment: the discrete state of the path.
std::vector<int> contact_key(const Model& model, int muscle, const State& state) {
  std::vector<int> key;
  for (const WrapContact& c : wrap_contacts(model, muscle, state)) {
    key.push_back(c.wrap);
    key.push_back(c.after_point);
  }
  return key;
}

TEST(WrappedPath, MomentArmsAreMinusDLengthDqWithTheTangentPointsMotion) {
  const Model model = leg_model();
  int checked = 0, wrapped = 0;
  for (int muscle = 0; muscle < 2; ++muscle) {
    for (double knee = -2.4; knee < 0.45; knee += 0.1) {
      for (double ankle : {-0.8, -0.2, 0.5}) {
        const State state = pose(model, knee, ankle);
        std::vector<double> arms(3);
        const double length = length_and_moment_arms(model, muscle, state, arms.data());
        EXPECT_EQ(length, muscle_tendon_length(model, muscle, state));
        const auto key = contact_key(model, muscle, state);
        if (!key.empty()) ++wrapped;
        for (int c = 0; c < 2; ++c) {
          const double h = 1e-6;
          State probe = state;
          probe.q[c] += h;
          update_kinematics(model, probe);
          const bool same_plus = contact_key(model, muscle, probe) == key;
          probe.q[c] -= 2 * h;
          update_kinematics(model, probe);
          if (!same_plus || contact_key(model, muscle, probe) != key) continue;
          const double fd = -(length_at(model, muscle, state, c, h) -
                              length_at(model, muscle, state, c, -h)) /
                            (2 * h);
          EXPECT_NEAR(arms[c], fd, 1e-8) << model.muscles[muscle].name << " about "
                                         << model.coordinates[c].name << " at knee " << knee;
          EXPECT_EQ(arms[c], moment_arm(model, muscle, c, state));
          ++checked;
        }
        // The arm's joint moves nothing of the path: exactly zero.
        EXPECT_EQ(arms[2], 0.0);
      }
    }
  }
  EXPECT_GT(checked, 300);
  EXPECT_GT(wrapped, 60);
}

TEST(WrappedPath, OneWrapIsTheConstructionReplacingItsSegment) {
  const Model model = leg_model();
  int wrapped = 0;
  for (double knee = -2.4; knee < 0.45; knee += 0.2) {
    const State state = pose(model, knee, 0.0);
    const auto contacts = wrap_contacts(model, 0, state);
    // The path by hand: the straight lines, with the shape's wrapped length in place
    // of whichever of the two lines it wraps (the first mandatory, else the one that
    // lengthens least).
    const Muscle& m = model.muscles[0];
    const WrapObject& cyl = model.wrap_objects[0];
    const RigidTransform& frame = state.segment_to_root[0];
    const Eigen::Matrix3d r = frame.rotation * wrap::wrap_rotation(cyl);
    const Eigen::Vector3d o = frame.apply(cyl.translation);
    double expected = 0;
    int chosen = -1;
    double best_change = 1e300;
    for (int i = 0; i < 2; ++i) {
      const Eigen::Vector3d a = point_in_root(model, m.points[i], state);
      const Eigen::Vector3d b = point_in_root(model, m.points[i + 1], state);
      expected += (b - a).norm();
      const Eigen::Vector3d aw = r.transpose() * (a - o), bw = r.transpose() * (b - o);
      const wrap::WrapSolution s =
          wrap::wrap_cylinder(cyl, aw, bw, wrap::CylinderTangents::Construction);
      if (!s.wraps()) continue;
      const double change = s.wrapped_length(aw, bw) - (aw - bw).norm();
      if (s.code == wrap::WrapCode::Mandatory) {
        best_change = change, chosen = i;
        break;
      }
      if (change < best_change) best_change = change, chosen = i;
    }
    if (chosen >= 0) expected += best_change;
    EXPECT_NEAR(muscle_tendon_length(model, 0, state), expected, 1e-15) << "knee " << knee;
    ASSERT_EQ(contacts.size(), chosen >= 0 ? 1u : 0u);
    if (chosen >= 0) {
      EXPECT_EQ(contacts[0].after_point, chosen);
      // Tangent points on the surface, in the root frame.
      for (const Eigen::Vector3d& x : {contacts[0].r1, contacts[0].r2}) {
        EXPECT_NEAR((r.transpose() * (x - o)).head<2>().norm(), cyl.radius, 1e-15);
      }
      ++wrapped;
    }
  }
  EXPECT_GT(wrapped, 4);
}

TEST(WrappedPath, SeveralWrapsAreIteratedToAConsistentSolution) {
  const Model model = leg_model();
  int both_on = 0;
  for (double knee = -2.4; knee < 0.45; knee += 0.1) {
    for (double ankle : {-0.9, -0.5, 0.0, 0.6}) {
      const State state = pose(model, knee, ankle);
      wrap::WrappedPath path;
      wrap::solve_wrapped_path(model, 1, state, path);
      ASSERT_TRUE(path.converged);
      int on = 0;
      for (int w = 0; w < path.wrap_count; ++w) on += path.wraps[w].on;
      if (on == 2) ++both_on;
      // Each wrap, solved again between its neighbours as they now are, stays put.
      for (int i = 0; i < path.node_count; ++i) {
        if (path.nodes[i].point >= 0 || path.nodes[i].second) continue;
        const wrap::PathWrap& w = path.wraps[path.nodes[i].wrap];
        const Eigen::Matrix3d to = w.rotation.transpose();
        const Eigen::Vector3d a = to * (path.nodes[i - 1].x - w.origin);
        const Eigen::Vector3d b = to * (path.nodes[i + 2].x - w.origin);
        const wrap::WrapSolution again = wrap::wrap_segment(
            model.wrap_objects[w.object], WrapMethod::Hybrid, a, b,
            wrap::CylinderTangents::Geodesic);
        ASSERT_TRUE(again.wraps());
        EXPECT_LT((again.r1 - w.solution.r1).norm(), 1e-12);
        EXPECT_LT((again.r2 - w.solution.r2).norm(), 1e-12);
      }
    }
  }
  EXPECT_GT(both_on, 5) << "the test should see both wraps touch at once";
}

TEST(WrappedPath, AWrapActsOnlyWithinItsRange) {
  Model model = leg_model();
  // Bent knee: the line from point 2 (thigh) to point 3 (shank) crosses the
  // cylinder, the line from 1 to 2 does not. With the range (1, 2) nothing wraps.
  const State state = pose(model, -1.5, 0.0);
  const auto contacts = wrap_contacts(model, 2, state);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].after_point, 1);
  model.muscles[2].wraps[0].first = 1;
  model.muscles[2].wraps[0].last = 2;
  EXPECT_TRUE(wrap_contacts(model, 2, state).empty());
  double straight = 0;
  for (int i = 0; i < 2; ++i) {
    straight += (point_in_root(model, model.muscles[2].points[i + 1], state) -
                 point_in_root(model, model.muscles[2].points[i], state))
                    .norm();
  }
  EXPECT_EQ(muscle_tendon_length(model, 2, state), straight);
  // An inactive object is skipped.
  model.muscles[2].wraps[0].first = -1;
  model.muscles[2].wraps[0].last = -1;
  model.wrap_objects[0].active = false;
  EXPECT_TRUE(wrap_contacts(model, 2, state).empty());
}

TEST(WrappedPath, ThePolylineFollowsTheArcOnTheSurface) {
  const Model model = leg_model();
  const State state = pose(model, -1.5, 0.0);
  const auto contacts = wrap_contacts(model, 0, state);
  ASSERT_EQ(contacts.size(), 1u);
  std::vector<Eigen::Vector3d> line;
  muscle_path_polyline(model, 0, state, line, 0.001);
  const double length = muscle_tendon_length(model, 0, state);
  double chords = 0;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) chords += (line[i + 1] - line[i]).norm();
  EXPECT_GT(line.size(), 5u + static_cast<std::size_t>(contacts[0].arc / 0.001) - 1);
  EXPECT_LE(chords, length + 1e-15);
  EXPECT_NEAR(chords, length, 1e-6);
  EXPECT_EQ(line.front(), point_in_root(model, model.muscles[0].points[0], state));
  EXPECT_EQ(line.back(), point_in_root(model, model.muscles[0].points[2], state));
}

TEST(WrappedPath, AWrappedPoseAllocatesNothing) {
  const Model model = leg_model();
  State state = pose(model, -1.5, -0.5);
  std::vector<double> arms(3);
  length_and_moment_arms(model, 1, state, arms.data());
  const long allocations = test::allocations_during([&] {
    for (int m = 0; m < 3; ++m) {
      length_and_moment_arms(model, m, state, arms.data());
      muscle_tendon_length(model, m, state);
      moment_arm(model, m, 0, state);
    }
  });
  EXPECT_EQ(allocations, 0);
}

}  // namespace
}  // namespace reconsim
