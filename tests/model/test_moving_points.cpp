// Moving path points (OpenSim's MovingPathPoint): a component of a point's position
// is a function of a coordinate. The path's length follows the function, and the
// moment arm about that coordinate gains the point's own velocity: checked against
// the definition r = -dL/dq by central differences, on the shipped model with two
// points of a knee muscle made to move with the knee angle.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "common/ShippedModel.h"
#include "reconsim/model/Kinematics.h"
#include "reconsim/model/MusclePath.h"

namespace reconsim {
namespace {

// The shipped model with RF's last point and BIFEMSH's first point moving with the
// knee: RF's insertion slides along the tibia's y and z axes, BIFEMSH's origin along
// the femur's x axis, each by a spline of the knee angle.
Model model_with_moving_points() {
  Model model = test::lower_limb();
  const int knee = model.find_coordinate("knee_angle");
  EXPECT_GE(knee, 0);
  const Coordinate& k = model.coordinates[knee];
  auto add_function = [&](const std::string& name, std::vector<double> y) {
    std::vector<double> x;
    for (std::size_t i = 0; i < y.size(); ++i) {
      x.push_back(k.range_min + (k.range_max - k.range_min) * i / (y.size() - 1));
    }
    model.functions.push_back(
        {name, ScalarFunction(FunctionKind::NaturalCubicSpline, std::move(x), std::move(y))});
    return static_cast<int>(model.functions.size()) - 1;
  };
  PathPoint& rf = model.muscles[model.find_muscle("RF")].points.back();
  rf.moving[1] = PointMotion{add_function("rf_y", {-0.04, -0.05, -0.045, -0.06, -0.07}), knee};
  rf.moving[2] = PointMotion{add_function("rf_z", {0.0, 0.004, 0.01, 0.006, 0.002}), knee};
  PathPoint& bifem = model.muscles[model.find_muscle("BIFEMSH")].points.front();
  bifem.moving[0] = PointMotion{add_function("bf_x", {0.005, 0.0, -0.004, 0.002, 0.0}), knee};
  return model;
}

TEST(MovingPoints, ThePointFollowsItsFunctionsInItsSegmentsFrame) {
  const Model model = model_with_moving_points();
  State state(model);
  const int knee = model.find_coordinate("knee_angle");
  state.q[knee] = -0.7;
  update_kinematics(model, state);
  const PathPoint& rf = model.muscles[model.find_muscle("RF")].points.back();
  const Eigen::Vector3d local = point_in_segment(model, rf, state);
  EXPECT_EQ(local.x(), rf.position.x());  // the fixed component stays
  EXPECT_EQ(local.y(), model.functions[rf.moving[1]->function].curve.value(-0.7));
  EXPECT_EQ(local.z(), model.functions[rf.moving[2]->function].curve.value(-0.7));
  const Eigen::Vector3d root = point_in_root(model, rf, state);
  EXPECT_LT((root - state.segment_to_root[rf.segment].apply(local)).norm(), 1e-15);
}

TEST(MovingPoints, LengthChangesWithTheFunctionAndOnlyTheMovingMuscles) {
  const Model fixed = test::lower_limb();
  const Model moving = model_with_moving_points();
  State a(fixed), b(moving);
  for (State* s : {&a, &b}) {
    s->q[fixed.find_coordinate("knee_angle")] = -0.9;
  }
  update_kinematics(fixed, a);
  update_kinematics(moving, b);
  for (int m = 0; m < static_cast<int>(fixed.muscles.size()); ++m) {
    const double la = muscle_tendon_length(fixed, m, a);
    const double lb = muscle_tendon_length(moving, m, b);
    const std::string& name = fixed.muscles[m].name;
    if (name == "RF" || name == "BIFEMSH") {
      EXPECT_GT(std::abs(la - lb), 1e-4) << name;
    } else {
      EXPECT_EQ(la, lb) << name;
    }
  }
  EXPECT_TRUE(
      muscle_depends_on(moving, moving.find_muscle("RF"), moving.find_coordinate("knee_angle"), b));
}

// A via point switching on or off within `margin`: the length has a kink there.
bool near_a_range_end(const Muscle& muscle, const State& state, double margin) {
  for (const PathPoint& point : muscle.points) {
    for (const CoordinateRange& r : point.ranges) {
      const double q = state.q[r.coordinate];
      if (std::abs(q - r.min) < margin || std::abs(q - r.max) < margin) return true;
    }
  }
  return false;
}

TEST(MovingPoints, MomentArmsEqualMinusTheDerivativeOfLengthAtRandomPoses) {
  const Model model = model_with_moving_points();
  State state(model);
  std::mt19937 rng(7);
  const double h = 1e-5;
  const int n = static_cast<int>(model.coordinates.size());
  std::vector<double> all(n);
  int compared = 0;
  for (int pose = 0; pose < 200; ++pose) {
    for (int c = 0; c < n; ++c) {
      const Coordinate& k = model.coordinates[c];
      state.q[c] =
          std::uniform_real_distribution<double>(k.range_min + 3 * h, k.range_max - 3 * h)(rng);
    }
    for (const char* name : {"RF", "BIFEMSH"}) {
      const int m = model.find_muscle(name);
      if (near_a_range_end(model.muscles[m], state, 3 * h)) continue;
      for (int c = 0; c < n; ++c) {
        const double saved = state.q[c];
        state.q[c] = saved + h;
        update_kinematics(model, state);
        const double plus = muscle_tendon_length(model, m, state);
        state.q[c] = saved - h;
        update_kinematics(model, state);
        const double minus = muscle_tendon_length(model, m, state);
        state.q[c] = saved;
        update_kinematics(model, state);
        update_velocities(model, state);
        const double analytic = moment_arm(model, m, c, state);
        EXPECT_NEAR(analytic, -(plus - minus) / (2 * h), 1e-7)
            << name << " about " << model.coordinates[c].name << " at pose " << pose;
        length_and_moment_arms(model, m, state, all.data());
        EXPECT_NEAR(all[c], analytic, 1e-15) << name;
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 200 * 2 * n * 9 / 10);
}

}  // namespace
}  // namespace reconsim
