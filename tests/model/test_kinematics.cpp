// Forward kinematics with SIMM's joint semantics, on small models built in code.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "reconsim/model/Kinematics.h"
#include "reconsim/model/MusclePath.h"
#include "reconsim/model/Units.h"

namespace reconsim {
namespace {

// Two segments joined by one joint whose rotations are identity functions of three
// coordinates (radians in, radians out) and whose translation is a constant.
Model two_segment_model(std::array<JointStep, 4> order, const Eigen::Vector3d& translation) {
  Model model;
  model.segments = {{"a", {}}, {"b", {}}};
  for (const char* name : {"q1", "q2", "q3"}) {
    Coordinate c;
    c.name = name;
    c.range_min = -kPi;
    c.range_max = kPi;
    model.coordinates.push_back(c);
  }
  model.functions.push_back({"identity", ScalarFunction(FunctionKind::NaturalCubicSpline,
                                                        {-10.0, 10.0}, {-10.0, 10.0})});
  Joint joint;
  joint.name = "j";
  joint.parent = 0;
  joint.child = 1;
  joint.order = order;
  for (int i = 0; i < 3; ++i) {
    joint.dofs[kTx + i].terms = {DofTerm::make_constant(translation[i])};
    joint.dofs[kR1 + i].terms = {DofTerm::make_function(0, i)};
  }
  model.joints.push_back(joint);
  return model;
}

constexpr std::array<JointStep, 4> kTR1R2R3{JointStep::Translation, JointStep::Rotation1,
                                             JointStep::Rotation2, JointStep::Rotation3};

Eigen::Matrix3d rotation(const Eigen::Vector3d& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

TEST(Kinematics, RotationsAreBodyFixedInTheGivenOrder) {
  Model model = two_segment_model(kTR1R2R3, Eigen::Vector3d(0.1, 0.2, 0.3));
  State state(model);
  state.q = {0.3, -0.7, 1.1};
  update_kinematics(model, state);
  // Body-fixed x, then y, then z: R = Rx(q1) * Ry(q2) * Rz(q3), after the translation.
  const Eigen::Matrix3d expected = rotation(Eigen::Vector3d::UnitX(), 0.3) *
                                   rotation(Eigen::Vector3d::UnitY(), -0.7) *
                                   rotation(Eigen::Vector3d::UnitZ(), 1.1);
  const RigidTransform& b = state.segment_to_root[1];
  EXPECT_LT((b.rotation - expected).norm(), 1e-14);
  EXPECT_LT((b.translation - Eigen::Vector3d(0.1, 0.2, 0.3)).norm(), 1e-15);
  // A point of b, fixed in b's frame.
  const Eigen::Vector3d p(0.05, -0.02, 0.4);
  EXPECT_LT((b.apply(p) - (expected * p + Eigen::Vector3d(0.1, 0.2, 0.3))).norm(), 1e-15);
}

TEST(Kinematics, OrderChangesTheResultAsSimmDoes) {
  // Appendix B's hip: order t r3 r1 r2, i.e. flexion about z first.
  Model model = two_segment_model({JointStep::Translation, JointStep::Rotation3,
                                   JointStep::Rotation1, JointStep::Rotation2},
                                  Eigen::Vector3d::Zero());
  State state(model);
  state.q = {0.4, 0.2, -0.5};
  update_kinematics(model, state);
  const Eigen::Matrix3d expected = rotation(Eigen::Vector3d::UnitZ(), -0.5) *
                                   rotation(Eigen::Vector3d::UnitX(), 0.4) *
                                   rotation(Eigen::Vector3d::UnitY(), 0.2);
  EXPECT_LT((state.segment_to_root[1].rotation - expected).norm(), 1e-14);
}

TEST(Kinematics, ATranslationAfterARotationActsAlongTheTurnedAxes) {
  Model model = two_segment_model({JointStep::Rotation3, JointStep::Translation,
                                   JointStep::Rotation1, JointStep::Rotation2},
                                  Eigen::Vector3d(1.0, 0.0, 0.0));
  State state(model);
  state.q = {0.0, 0.0, kPi / 2};
  update_kinematics(model, state);
  // Turned 90 degrees about z first, x now points along the parent's y.
  EXPECT_LT((state.segment_to_root[1].translation - Eigen::Vector3d(0, 1, 0)).norm(), 1e-15);
}

TEST(Kinematics, AJointListedChildFirstIsWalkedBackwards) {
  Model forward = two_segment_model(kTR1R2R3, Eigen::Vector3d(0.1, -0.4, 0.02));
  forward.segments.push_back({"c", {}});
  Joint second = forward.joints[0];
  second.name = "k";
  second.parent = 1;
  second.child = 2;
  forward.joints.push_back(second);
  // The same chain, with joint k listed as (c, b): c is then the "parent" of b.
  // Walking from the root a, joint k must be inverted to place c.
  Model backward = forward;
  std::swap(backward.joints[1].parent, backward.joints[1].child);
  State fs(forward), bs(backward);
  fs.q = bs.q = {0.2, 0.5, -0.3};
  update_kinematics(forward, fs);
  update_kinematics(backward, bs);
  ASSERT_TRUE(bs.walk[1].reversed);
  // In `backward`, b = c * J, so c = b * J^-1; in `forward`, c = b * J.
  const RigidTransform j = joint_transform(forward, forward.joints[1], fs);
  const RigidTransform expected_c = fs.segment_to_root[1] * j.inverse();
  EXPECT_LT((bs.segment_to_root[2].rotation - expected_c.rotation).norm(), 1e-14);
  EXPECT_LT((bs.segment_to_root[2].translation - expected_c.translation).norm(), 1e-14);
}

TEST(Kinematics, UnconnectedSegmentsAndLoopsAreErrors) {
  Model model = two_segment_model(kTR1R2R3, Eigen::Vector3d::Zero());
  model.segments.push_back({"floating", {}});
  EXPECT_THROW(State{model}, std::invalid_argument);
  Model loop = two_segment_model(kTR1R2R3, Eigen::Vector3d::Zero());
  loop.joints.push_back(loop.joints[0]);
  loop.joints[1].name = "again";
  EXPECT_THROW(State{loop}, std::invalid_argument);
}

TEST(Kinematics, ClampedCoordinatesAreHeldInTheirRange) {
  Model model = two_segment_model(kTR1R2R3, Eigen::Vector3d::Zero());
  model.coordinates[0].range_min = -0.5;
  model.coordinates[0].range_max = 0.5;
  model.coordinates[1].clamped = false;
  State state(model);
  state.q = {2.0, 5.0, 0.0};
  update_kinematics(model, state);
  EXPECT_EQ(state.q[0], 0.5);
  EXPECT_EQ(state.q[1], 5.0);
}

TEST(MusclePath, LengthSumsTheActiveSegments) {
  Model model = two_segment_model(kTR1R2R3, Eigen::Vector3d(0.0, -0.4, 0.0));
  Muscle muscle;
  muscle.name = "m";
  PathPoint origin{Eigen::Vector3d(0.03, -0.1, 0.0), 0, {}};
  PathPoint via{Eigen::Vector3d(0.05, 0.0, 0.0), 1, {{2, -0.2, 0.2}}};  // only near q3 = 0
  PathPoint insertion{Eigen::Vector3d(0.02, -0.1, 0.0), 1, {}};
  muscle.points = {origin, via, insertion};
  model.muscles.push_back(muscle);
  State state(model);
  // q3 = 0: all three points; b sits 0.4 below a.
  const double expected = (Eigen::Vector3d(0.05, -0.4, 0) - Eigen::Vector3d(0.03, -0.1, 0)).norm() +
                          (Eigen::Vector3d(0.02, -0.5, 0) - Eigen::Vector3d(0.05, -0.4, 0)).norm();
  EXPECT_NEAR(muscle_tendon_length(model, 0, state), expected, 1e-15);
  // q3 = 0.5: the via point drops out. A revolute joint: the law of cosines gives
  // the distance between a fixed point and a point turning about z by 0.5 rad.
  state.q = {0.0, 0.0, 0.5};
  update_kinematics(model, state);
  const Eigen::Vector3d turned = Eigen::Vector3d(0, -0.4, 0) +
                                 rotation(Eigen::Vector3d::UnitZ(), 0.5) *
                                     Eigen::Vector3d(0.02, -0.1, 0.0);
  EXPECT_NEAR(muscle_tendon_length(model, 0, state), (turned - origin.position).norm(), 1e-15);
  EXPECT_FALSE(is_point_active(muscle.points[1], state));
}

}  // namespace
}  // namespace reconsim
