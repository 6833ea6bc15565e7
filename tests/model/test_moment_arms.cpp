// Moment arms by the partial-velocity method (section 3.2.4) against the definition
// r = -dL/dq: a central finite difference of muscle-tendon length on the shipped
// model at many random poses, the cross-product formula for a pin joint, and small
// models built in code for spline-driven translations and joints listed child-first.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "common/ShippedModel.h"
#include "reconsim/model/Kinematics.h"
#include "reconsim/model/MusclePath.h"
#include "reconsim/model/Units.h"

namespace reconsim {
namespace {

using test::lower_limb;

// Muscle-tendon length at the state's q with one coordinate moved by `delta`.
double length_at(const Model& model, int muscle, State& state, int coordinate, double delta) {
  const double saved = state.q[coordinate];
  state.q[coordinate] = saved + delta;
  update_kinematics(model, state);
  const double length = muscle_tendon_length(model, muscle, state);
  state.q[coordinate] = saved;
  return length;
}

// -(L(q+h) - L(q-h)) / 2h; leaves the state's kinematics at q.
double finite_difference_moment_arm(const Model& model, int muscle, State& state, int coordinate,
                                    double h) {
  const double plus = length_at(model, muscle, state, coordinate, +h);
  const double minus = length_at(model, muscle, state, coordinate, -h);
  update_kinematics(model, state);
  return -(plus - minus) / (2.0 * h);
}

// True when a path point of the muscle switches on or off within `margin` of the
// state's coordinate values: the length is not differentiable there.
bool near_range_boundary(const Model& model, int muscle, const State& state, double margin) {
  for (const PathPoint& point : model.muscles[muscle].points) {
    for (const CoordinateRange& range : point.ranges) {
      const double q = state.q[range.coordinate];
      if (std::abs(q - range.min) < margin || std::abs(q - range.max) < margin) return true;
    }
  }
  return false;
}

// A uniformly random pose, kept `margin` inside each coordinate's range so that
// the finite difference is not clamped.
void random_pose(const Model& model, std::mt19937& rng, double margin, State& state) {
  for (std::size_t c = 0; c < model.coordinates.size(); ++c) {
    const Coordinate& coordinate = model.coordinates[c];
    std::uniform_real_distribution<double> u(coordinate.range_min + margin,
                                             coordinate.range_max - margin);
    state.q[c] = u(rng);
  }
}

// Checks every muscle of `model` about every coordinate at the state's pose:
// moment_arm() and moment_arms() against the finite difference. Returns how many
// (muscle, coordinate) pairs were compared: a caller checks it, because a muscle near a
// range boundary is skipped, and a check that skipped every muscle would pass.
[[nodiscard]] int check_against_finite_differences(const Model& model, State& state, double h,
                                                   double tolerance, const std::string& where,
                                                   double* max_error = nullptr) {
  const int n = static_cast<int>(model.coordinates.size());
  const int muscles = static_cast<int>(model.muscles.size());
  // Every muscle's length at q + h and q - h in each coordinate: [coordinate][muscle].
  std::vector<double> plus(static_cast<std::size_t>(n) * muscles);
  std::vector<double> minus(plus.size());
  for (int c = 0; c < n; ++c) {
    const double saved = state.q[c];
    for (double sign : {+1.0, -1.0}) {
      state.q[c] = saved + sign * h;
      update_kinematics(model, state);
      for (int m = 0; m < muscles; ++m) {
        (sign > 0 ? plus : minus)[static_cast<std::size_t>(c) * muscles + m] =
            muscle_tendon_length(model, m, state);
      }
    }
    state.q[c] = saved;
  }
  update_kinematics(model, state);
  update_velocities(model, state);
  std::vector<double> all(n);
  int compared = 0;
  for (int m = 0; m < muscles; ++m) {
    if (near_range_boundary(model, m, state, 2.0 * h)) continue;
    moment_arms(model, m, state, all.data());
    for (int c = 0; c < n; ++c) {
      const std::size_t k = static_cast<std::size_t>(c) * muscles + m;
      const double fd = -(plus[k] - minus[k]) / (2.0 * h);
      const double analytic = moment_arm(model, m, c, state);
      if (max_error) *max_error = std::max(*max_error, std::abs(analytic - fd));
      EXPECT_NEAR(analytic, fd, tolerance) << where << ": muscle " << model.muscles[m].name
                                           << " about " << model.coordinates[c].name;
      EXPECT_EQ(all[c], analytic) << where << ": moment_arms and moment_arm differ for "
                                  << model.muscles[m].name << " about "
                                  << model.coordinates[c].name;
      ++compared;
    }
  }
  return compared;
}

constexpr double kStep = 1e-5;  // radians (or metres), for the shipped model
// The models built in code have short lines (large third derivatives of length):
// a smaller step keeps the difference's truncation error below 1e-10.
constexpr double kSmallStep = 2e-6;

TEST(MomentArms, EveryMuscleOfTheShippedModelMatchesAFiniteDifferenceAtRandomPoses) {
  const Model& model = lower_limb();
  ASSERT_EQ(model.coordinates.size(), 7u);
  State state(model);
  std::mt19937 rng(19900820);
  const int poses = 500;
  int compared = 0;
  double max_error = 0;
  for (int p = 0; p < poses; ++p) {
    random_pose(model, rng, 2.0 * kStep, state);
    compared += check_against_finite_differences(model, state, kStep, 1e-6,
                                                 "pose " + std::to_string(p), &max_error);
  }
  RecordProperty("compared", compared);
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", max_error);
  RecordProperty("max_error_m", text);
  // Only a few triples lie within the step of a via point's range boundary.
  EXPECT_GT(compared, poses * 7 * static_cast<int>(model.muscles.size()) * 9 / 10);
}

TEST(MomentArms, ShippedModelAtTheDefaultPoseAndAcrossTheWholeKneeRange) {
  // The knee's tibiofemoral and patellar translations are splines of knee_angle and
  // the wrapping points switch with it: check every degree of its range.
  const Model& model = lower_limb();
  // Clamped coordinates cannot be differenced across their range ends: keep the
  // pose 2h inside (the default knee angle, 0, is the end of its range).
  auto inside = [&](State& state) {
    for (std::size_t c = 0; c < state.q.size(); ++c) {
      state.q[c] = std::clamp(state.q[c], model.coordinates[c].range_min + 2 * kStep,
                              model.coordinates[c].range_max - 2 * kStep);
    }
  };
  const int pairs = static_cast<int>(model.muscles.size() * model.coordinates.size());
  State state(model);
  inside(state);
  EXPECT_GT(check_against_finite_differences(model, state, kStep, 1e-6, "default pose"),
            pairs * 9 / 10);
  const int knee = test::coordinate("knee_angle");
  int compared = 0, poses = 0;
  for (int deg = -90; deg <= 0; ++deg, ++poses) {
    state.q = State(model).q;
    state.q[knee] = degrees_to_radians(deg);
    inside(state);
    compared += check_against_finite_differences(model, state, kStep, 1e-6,
                                                 "knee " + std::to_string(deg) + " deg");
  }
  EXPECT_GT(compared, poses * pairs * 9 / 10);
}

TEST(MomentArms, AMuscleSpanningNoJointOfACoordinateHasNoMomentArmAboutIt) {
  const Model& model = lower_limb();
  State state(model);
  update_kinematics(model, state);
  update_velocities(model, state);
  // GMED1 runs pelvis to femur: only the hip coordinates move it.
  const int gmed1 = test::muscle("GMED1");
  for (const char* name : {"knee_angle", "ankle_angle", "subtalar_angle", "mtp_angle"}) {
    EXPECT_EQ(moment_arm(model, gmed1, test::coordinate(name), state), 0.0) << name;
  }
  // SOL runs tibia to calcaneus: nothing at the hip or the knee.
  const int sol = test::muscle("SOL");
  for (const char* name : {"hip_flexion", "hip_adduction", "hip_rotation", "knee_angle"}) {
    EXPECT_EQ(moment_arm(model, sol, test::coordinate(name), state), 0.0) << name;
  }
  EXPECT_LT(moment_arm(model, sol, test::coordinate("ankle_angle"), state), 0.0)
      << "the soleus is a plantarflexor (dorsiflexion is positive)";
}

// ---------------------------------------------------------------------------
// Small models built in code.

Coordinate make_coordinate(const char* name, double min, double max,
                           CoordinateKind kind = CoordinateKind::Rotational) {
  Coordinate c;
  c.name = name;
  c.kind = kind;
  c.range_min = min;
  c.range_max = max;
  return c;
}

int add_function(Model& model, const char* name, FunctionKind kind, std::vector<double> x,
                 std::vector<double> y) {
  model.functions.push_back({name, ScalarFunction(kind, std::move(x), std::move(y))});
  return static_cast<int>(model.functions.size()) - 1;
}

Muscle make_muscle(const char* name, std::vector<std::pair<int, Eigen::Vector3d>> points) {
  Muscle m;
  m.name = name;
  for (const auto& [segment, position] : points) {
    PathPoint p;
    p.segment = segment;
    p.position = position;
    m.points.push_back(p);
  }
  return m;
}

// Segment a (root) and b joined by a pin joint about unit axis `axis` through
// `center` (in a's frame): translation `center`, then r1 = q about `axis`.
Model pin_joint_model(const Eigen::Vector3d& axis, const Eigen::Vector3d& center) {
  Model model;
  model.segments = {{"a", {}}, {"b", {}}};
  model.coordinates.push_back(make_coordinate("q", -kPi, kPi));
  const int identity = add_function(model, "identity", FunctionKind::NaturalCubicSpline,
                                    {-10.0, 10.0}, {-10.0, 10.0});
  Joint joint;
  joint.name = "pin";
  joint.parent = 0;
  joint.child = 1;
  joint.order = {JointStep::Translation, JointStep::Rotation1, JointStep::Rotation2,
                 JointStep::Rotation3};
  // Any two axes completing the frame: their dofs are constant zero.
  const Eigen::Vector3d other = axis.unitOrthogonal();
  joint.axes = {axis, other, axis.cross(other)};
  for (int i = 0; i < 3; ++i) joint.dofs[kTx + i].terms = {DofTerm::make_constant(center[i])};
  joint.dofs[kR1].terms = {DofTerm::make_function(identity, 0)};
  joint.dofs[kR2].terms = {DofTerm::make_constant(0.0)};
  joint.dofs[kR3].terms = {DofTerm::make_constant(0.0)};
  model.joints.push_back(joint);
  return model;
}

TEST(MomentArms, APinJointGivesTheCrossProductMomentArm) {
  // For a pin about unit axis k through c, with the origin p_o fixed in the parent
  // and the insertion p_i in the child (both in the root frame), L = |p_i - p_o| and
  // dp_i/dq = k x (p_i - c), so
  //   r = -dL/dq = -u . (k x (p_i - c)),  u = (p_i - p_o) / L
  //     = ((p_i - c) x (p_o - c)) . k / |p_i - p_o|.
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> coordinate(-0.2, 0.2);
  std::uniform_real_distribution<double> angle(-3.0, 3.0);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector3d axis =
        Eigen::Vector3d(coordinate(rng), coordinate(rng), coordinate(rng)).normalized();
    const Eigen::Vector3d center(coordinate(rng), coordinate(rng), coordinate(rng));
    Model model = pin_joint_model(axis, center);
    const Eigen::Vector3d origin_local(coordinate(rng), coordinate(rng), coordinate(rng));
    const Eigen::Vector3d insertion_local(coordinate(rng), coordinate(rng), coordinate(rng));
    model.muscles.push_back(make_muscle("m", {{0, origin_local}, {1, insertion_local}}));
    State state(model);
    state.q[0] = angle(rng);
    update_kinematics(model, state);
    update_velocities(model, state);
    const Eigen::Vector3d p_o = state.segment_to_root[0].apply(origin_local);
    const Eigen::Vector3d p_i = state.segment_to_root[1].apply(insertion_local);
    // The child's placement is the pin's: rotation about k through c.
    const Eigen::Vector3d expected_p_i =
        center + Eigen::AngleAxisd(state.q[0], axis).toRotationMatrix() * insertion_local;
    ASSERT_LT((p_i - expected_p_i).norm(), 1e-14);
    const double expected = (p_i - center).cross(p_o - center).dot(axis) / (p_i - p_o).norm();
    EXPECT_NEAR(moment_arm(model, 0, 0, state), expected, 1e-12) << "trial " << trial;
    // And so a muscle whose force would turn b positively about k has r > 0.
    EXPECT_NEAR(finite_difference_moment_arm(model, 0, state, 0, kStep), expected, 1e-9);
  }
}

TEST(MomentArms, PinJointSignConventionPositiveMomentArmDrivesTheCoordinatePositive) {
  // Axis z through the origin; insertion on +x of b, origin on +y of a: turning b
  // positively about z brings the insertion towards the origin, so the muscle
  // shortens and its force drives q positive.
  Model model = pin_joint_model(Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero());
  model.muscles.push_back(
      make_muscle("m", {{0, Eigen::Vector3d(0, 1, 0)}, {1, Eigen::Vector3d(1, 0, 0)}}));
  State state(model);
  update_kinematics(model, state);
  update_velocities(model, state);
  // r = (x cross y) . z / sqrt(2) = 1 / sqrt(2).
  EXPECT_NEAR(moment_arm(model, 0, 0, state), 1.0 / std::sqrt(2.0), 1e-15);
}

// Three segments a (root) - b - c. Joint ab has an r3 rotation and tx, ty that are
// natural cubic splines of q1 (as the knee's f5, f6 are of knee_angle), and a
// constant tz. Joint bc is a general joint with a translation step between
// rotations, rotations driven by q2, q3 (and q1 through a spline), and a tx
// driven by a translational coordinate q4.
Model spline_chain_model() {
  Model model;
  model.segments = {{"a", {}}, {"b", {}}, {"c", {}}};
  model.coordinates.push_back(make_coordinate("q1", -2.0, 0.2));
  model.coordinates.push_back(make_coordinate("q2", -1.0, 1.0));
  model.coordinates.push_back(make_coordinate("q3", -1.0, 1.0));
  model.coordinates.push_back(make_coordinate("q4", -0.05, 0.05, CoordinateKind::Translational));
  const int identity = add_function(model, "identity", FunctionKind::NaturalCubicSpline,
                                    {-10.0, 10.0}, {-10.0, 10.0});
  // Shaped like f5 and f6 of Appendix B (knee_angle in radians -> metres).
  const int tx = add_function(
      model, "tx", FunctionKind::NaturalCubicSpline,
      {-2.0944, -1.74533, -1.39626, -1.0472, -0.698132, -0.349066, -0.174533, 0.197344},
      {-0.0032, 0.00179, 0.00411, 0.0041, 0.00212, -0.0010, -0.0031, -0.005227});
  const int ty = add_function(model, "ty", FunctionKind::NaturalCubicSpline,
                              {-2.0944, -1.22173, -0.523599, -0.349066, -0.174533, 0.159149},
                              {-0.4226, -0.4082, -0.399, -0.3976, -0.3966, -0.395264});
  const int twist = add_function(model, "twist", FunctionKind::NaturalCubicSpline,
                                 {-2.0, -1.0, 0.0, 0.2}, {0.1, -0.05, 0.02, 0.0});
  const int stretch =
      add_function(model, "stretch", FunctionKind::Linear, {-1.0, 1.0}, {-0.5, 1.5});

  Joint ab;
  ab.name = "ab";
  ab.parent = 0;
  ab.child = 1;
  ab.order = {JointStep::Translation, JointStep::Rotation3, JointStep::Rotation1,
              JointStep::Rotation2};
  ab.dofs[kTx].terms = {DofTerm::make_function(tx, 0)};
  ab.dofs[kTy].terms = {DofTerm::make_function(ty, 0)};
  ab.dofs[kTz].terms = {DofTerm::make_constant(0.01)};
  ab.dofs[kR1].terms = {DofTerm::make_constant(0.0)};
  ab.dofs[kR2].terms = {DofTerm::make_constant(0.0)};
  ab.dofs[kR3].terms = {DofTerm::make_function(identity, 0)};
  model.joints.push_back(ab);

  Joint bc;
  bc.name = "bc";
  bc.parent = 1;
  bc.child = 2;
  bc.order = {JointStep::Rotation1, JointStep::Translation, JointStep::Rotation3,
              JointStep::Rotation2};
  bc.axes = {Eigen::Vector3d(0.3, 0.1, 0.9).normalized(),
             Eigen::Vector3d(0.0, 1.0, 0.2).normalized(),
             Eigen::Vector3d(1.0, -0.4, 0.1).normalized()};
  bc.dofs[kTx].terms = {DofTerm::make_constant(0.02), DofTerm::make_function(identity, 3)};
  bc.dofs[kTy].terms = {DofTerm::make_constant(-0.3)};
  bc.dofs[kTz].terms = {DofTerm::make_function(stretch, 2)};
  bc.dofs[kR1].terms = {DofTerm::make_function(identity, 1), DofTerm::make_function(twist, 0)};
  bc.dofs[kR2].terms = {DofTerm::make_function(identity, 2)};
  bc.dofs[kR3].terms = {DofTerm::make_constant(0.3), DofTerm::make_function(twist, 1)};
  model.joints.push_back(bc);

  // One muscle per pair of segments, and one across all three with a via point in b.
  model.muscles.push_back(make_muscle(
      "ab", {{0, Eigen::Vector3d(0.03, -0.35, 0.01)}, {1, Eigen::Vector3d(0.04, -0.05, 0.0)}}));
  model.muscles.push_back(make_muscle(
      "bc", {{1, Eigen::Vector3d(-0.02, -0.1, 0.01)}, {2, Eigen::Vector3d(0.05, 0.02, -0.03)}}));
  model.muscles.push_back(make_muscle("abc", {{0, Eigen::Vector3d(-0.03, -0.3, 0.02)},
                                              {1, Eigen::Vector3d(-0.04, -0.02, 0.0)},
                                              {1, Eigen::Vector3d(-0.03, -0.2, 0.01)},
                                              {2, Eigen::Vector3d(-0.05, 0.01, 0.02)}}));
  return model;
}

// The models built in code have no ranges on their points: every pair is compared.
void check_random_poses(const Model& model, int poses, unsigned seed, const char* what) {
  State state(model);
  std::mt19937 rng(seed);
  int compared = 0;
  for (int p = 0; p < poses; ++p) {
    random_pose(model, rng, 2.0 * kSmallStep, state);
    compared += check_against_finite_differences(model, state, kSmallStep, 1e-9,
                                                 std::string(what) + " pose " + std::to_string(p));
  }
  EXPECT_EQ(compared, poses * static_cast<int>(model.muscles.size() * model.coordinates.size()))
      << what;
}

TEST(MomentArms, JointTranslationsThatAreSplinesOfTheCoordinateMatchAFiniteDifference) {
  const Model model = spline_chain_model();
  check_random_poses(model, 200, 7, "spline chain");
  // The instant centre moves: the moment arm about q1 is not the fixed-axis one.
  State state(model);
  state.q[0] = -1.0;
  update_kinematics(model, state);
  update_velocities(model, state);
  const Eigen::Vector3d p_o = state.segment_to_root[0].apply(model.muscles[0].points[0].position);
  const Eigen::Vector3d p_i = state.segment_to_root[1].apply(model.muscles[0].points[1].position);
  const Eigen::Vector3d c = state.segment_to_root[1].translation;
  const double fixed_axis =
      (p_i - c).cross(p_o - c).dot(Eigen::Vector3d::UnitZ()) / (p_i - p_o).norm();
  const double r = moment_arm(model, 0, 0, state);
  EXPECT_GT(std::abs(r - fixed_axis), 1e-4) << "the translations' rates must count";
}

TEST(MomentArms, AJointListedChildFirstMatchesAFiniteDifference) {
  // The same chain with joint bc listed as (c, b), and, separately, joint ab
  // listed as (b, a), so that the walk inverts one joint, or both.
  const Model forward = spline_chain_model();
  for (int variant = 0; variant < 3; ++variant) {
    Model reversed = forward;
    if (variant == 0 || variant == 2)
      std::swap(reversed.joints[1].parent, reversed.joints[1].child);
    if (variant == 1 || variant == 2)
      std::swap(reversed.joints[0].parent, reversed.joints[0].child);
    State state(reversed);
    if (variant == 0 || variant == 2) {
      ASSERT_TRUE(state.walk[1].reversed);
    }
    if (variant == 1 || variant == 2) {
      ASSERT_TRUE(state.walk[0].reversed);
    }
    check_random_poses(reversed, 100, 11 + variant,
                       ("reversed variant " + std::to_string(variant)).c_str());
  }
}

TEST(MomentArms, TheRootNeedNotBeTheParentOfAnyJoint) {
  // The shipped model's chain, walked from the toes: every joint is reversed.
  Model model = lower_limb();
  const int toes = model.find_segment("toes");
  ASSERT_GE(toes, 0);
  // The root is the first segment: move the toes there and renumber the references.
  std::vector<int> renumber(model.segments.size());
  for (int s = 0; s < static_cast<int>(model.segments.size()); ++s) {
    renumber[s] = s == toes ? 0 : (s < toes ? s + 1 : s);
  }
  std::vector<Segment> segments(model.segments.size());
  for (int s = 0; s < static_cast<int>(model.segments.size()); ++s) {
    segments[renumber[s]] = model.segments[s];
  }
  model.segments = segments;
  for (Joint& j : model.joints) {
    j.parent = renumber[j.parent];
    j.child = renumber[j.child];
  }
  for (Muscle& m : model.muscles) {
    for (PathPoint& p : m.points) p.segment = renumber[p.segment];
  }
  State state(model);
  for (const KinematicStep& step : state.walk) {
    if (model.joints[step.joint].name != "tp") {
      EXPECT_TRUE(step.reversed) << model.joints[step.joint].name;
    }
  }
  // Lengths do not depend on which segment is the root, so neither do moment arms.
  const Model& original = lower_limb();
  State reference(original);
  std::mt19937 rng(5);
  const int poses = 30;
  int compared = 0;
  for (int p = 0; p < poses; ++p) {
    random_pose(original, rng, 2.0 * kStep, reference);
    state.q = reference.q;
    update_kinematics(original, reference);
    update_velocities(original, reference);
    update_kinematics(model, state);
    update_velocities(model, state);
    for (int m = 0; m < static_cast<int>(model.muscles.size()); ++m) {
      EXPECT_NEAR(muscle_tendon_length(model, m, state),
                  muscle_tendon_length(original, m, reference), 1e-12);
      for (int c = 0; c < static_cast<int>(model.coordinates.size()); ++c) {
        EXPECT_NEAR(moment_arm(model, m, c, state), moment_arm(original, m, c, reference), 1e-12)
            << model.muscles[m].name << " about " << model.coordinates[c].name;
      }
    }
    compared += check_against_finite_differences(model, state, kStep, 1e-6,
                                                 "rooted at the toes, pose " + std::to_string(p));
  }
  EXPECT_GT(compared,
            poses * static_cast<int>(model.muscles.size() * model.coordinates.size()) * 9 / 10);
}

TEST(MomentArms, AViaPointSwitchesTheMomentArmOnlyInsideItsRange) {
  // A three-point muscle over the pin with a via point active only for q in
  // [-0.5, 0.5]: outside that range the moment arm is the two-point one.
  Model model = pin_joint_model(Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero());
  Muscle m = make_muscle("m", {{0, Eigen::Vector3d(0, 0.3, 0)},
                               {0, Eigen::Vector3d(0.05, 0.05, 0)},
                               {1, Eigen::Vector3d(0.02, -0.3, 0)}});
  m.points[1].ranges = {{0, -0.5, 0.5}};
  model.muscles.push_back(m);
  Model direct = model;
  direct.muscles[0].points.erase(direct.muscles[0].points.begin() + 1);
  State state(model), direct_state(direct);
  for (double q : {-1.0, -0.7, -0.3, 0.0, 0.2, 0.49, 0.51, 1.2}) {
    state.q[0] = direct_state.q[0] = q;
    update_kinematics(model, state);
    update_velocities(model, state);
    update_kinematics(direct, direct_state);
    update_velocities(direct, direct_state);
    const bool inside = std::abs(q) <= 0.5;
    const double r = moment_arm(model, 0, 0, state);
    const double r_direct = moment_arm(direct, 0, 0, direct_state);
    if (inside) {
      EXPECT_GT(std::abs(r - r_direct), 1e-3) << q;
    } else {
      EXPECT_EQ(r, r_direct) << q;
    }
    EXPECT_NEAR(r, finite_difference_moment_arm(model, 0, state, 0, kStep), 1e-9) << q;
  }
}

}  // namespace
}  // namespace reconsim
