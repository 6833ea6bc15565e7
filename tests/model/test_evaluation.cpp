// Evaluating the whole model at a pose (ARCHITECTURE.md, "Model and state"):
// f(const Model&, State&) allocates nothing once the state is made, gives the
// same numbers on many threads at once, never changes the model, and its joint
// moments are force times moment arm, summed by the groups' named directions.
#include <gtest/gtest.h>

#include <random>
#include <thread>
#include <vector>

#include "common/ShippedModel.h"
#include "model/AllocationCounter.h"
#include "reconsim/model/Kinematics.h"
#include "reconsim/model/ModelCompare.h"
#include "reconsim/model/MusclePath.h"
#include "reconsim/model/MuscleTendon.h"
#include "reconsim/model/Sweep.h"
#include "reconsim/model/Units.h"

namespace reconsim {
namespace {

using test::allocations_during;
using test::lower_limb;

void random_pose(const Model& model, std::mt19937& rng, State& state) {
  for (std::size_t c = 0; c < model.coordinates.size(); ++c) {
    std::uniform_real_distribution<double> u(model.coordinates[c].range_min,
                                             model.coordinates[c].range_max);
    state.q[c] = u(rng);
  }
}

bool same_equilibrium(const MuscleTendonEquilibrium& a, const MuscleTendonEquilibrium& b) {
  return a.muscle_tendon_length == b.muscle_tendon_length && a.fiber_length == b.fiber_length &&
         a.normalized_fiber_length == b.normalized_fiber_length &&
         a.pennation_angle == b.pennation_angle && a.tendon_length == b.tendon_length &&
         a.tendon_stretch == b.tendon_stretch && a.tendon_strain == b.tendon_strain &&
         a.tendon_force == b.tendon_force && a.active_fiber_force == b.active_fiber_force &&
         a.passive_fiber_force == b.passive_fiber_force && a.slack == b.slack &&
         a.iterations == b.iterations;
}

TEST(Evaluation, TheAllocationCounterSeesAllocations) {
  // The measurement itself works: a vector that grows is counted.
  std::vector<int> v;
  EXPECT_GE(allocations_during([&] { v.resize(1000); }), 1);
  EXPECT_EQ(allocations_during([] {}), 0);
}

TEST(Evaluation, EvaluatingAPoseAllocatesNothingOnceTheStateWasEvaluated) {
  const Model& model = lower_limb();
  State state(model);
  // The first evaluation sizes the state's results (and is seen to allocate).
  EXPECT_GE(allocations_during([&] { evaluate_pose(model, state); }), 1);
  std::mt19937 rng(3);
  long total = 0;
  for (int p = 0; p < 50; ++p) {
    random_pose(model, rng, state);
    total += allocations_during([&] { evaluate_pose(model, state); });
  }
  // Poses at range ends and beyond them (clamped), where via points switch.
  const int knee = test::coordinate("knee_angle");
  for (double deg : {-200.0, -90.0, -83.651838089100195, -44.117750225073387, 0.0, 30.0}) {
    state.q[knee] = degrees_to_radians(deg);
    total += allocations_during([&] { evaluate_pose(model, state); });
  }
  EXPECT_EQ(total, 0) << "heap allocations in evaluate_pose";
  // A copy of an evaluated state is ready too.
  State copy = state;
  EXPECT_EQ(allocations_during([&] { evaluate_pose(model, copy); }), 0);
}

TEST(Evaluation, EvaluatingSomeMusclesAllocatesNothingEither) {
  const Model& model = lower_limb();
  State state(model);
  const std::vector<int> muscles = test::group("knee_ext");
  evaluate_muscles(model, muscles, state);
  std::mt19937 rng(4);
  long total = 0;
  for (int p = 0; p < 20; ++p) {
    random_pose(model, rng, state);
    total += allocations_during([&] { evaluate_muscles(model, muscles, state); });
  }
  EXPECT_EQ(total, 0);
}

TEST(Evaluation, ThePartsOfAnEvaluationAreTheEnginesFunctions) {
  const Model& model = lower_limb();
  State state(model);
  std::mt19937 rng(8);
  const int n = static_cast<int>(model.coordinates.size());
  std::vector<double> arms(n);
  for (int p = 0; p < 10; ++p) {
    random_pose(model, rng, state);
    evaluate_pose(model, state);
    ASSERT_EQ(state.muscles.size(), model.muscles.size());
    ASSERT_EQ(state.moment_arms.size(), model.muscles.size() * model.coordinates.size());
    for (int m = 0; m < static_cast<int>(model.muscles.size()); ++m) {
      // The solver started where evaluate_pose starts it: from the muscle's guess.
      const MuscleTendonParameters parameters = MuscleTendonParameters::of(model, m);
      EquilibriumGuess guess;  // filled as it is used, from any order the same
      guess.reset(parameters);
      const MuscleTendonEquilibrium expected =
          solve_isometric(parameters, muscle_tendon_length(model, m, state), &guess);
      EXPECT_TRUE(same_equilibrium(state.muscles[m], expected)) << model.muscles[m].name;
      moment_arms(model, m, state, arms.data());
      for (int c = 0; c < n; ++c) EXPECT_EQ(state.moment_arm(m, c), arms[c]);
    }
  }
}

TEST(Evaluation, EvaluatingSomeMusclesLeavesTheOthersAsTheyWere) {
  const Model& model = lower_limb();
  State state(model);
  evaluate_pose(model, state);
  const std::vector<MuscleTendonEquilibrium> before = state.muscles;
  const std::vector<double> arms_before = state.moment_arms;
  const int sol = test::muscle("SOL"), rf = test::muscle("RF");
  state.q[test::coordinate("ankle_angle")] = degrees_to_radians(20);
  state.q[test::coordinate("knee_angle")] = degrees_to_radians(-60);
  evaluate_muscles(model, {sol, rf}, state);
  State full = state;
  evaluate_pose(model, full);
  const int n = static_cast<int>(model.coordinates.size());
  for (int m = 0; m < static_cast<int>(model.muscles.size()); ++m) {
    const bool listed = m == sol || m == rf;
    const MuscleTendonEquilibrium& expected = listed ? full.muscles[m] : before[m];
    EXPECT_TRUE(same_equilibrium(state.muscles[m], expected)) << model.muscles[m].name;
    for (int c = 0; c < n; ++c) {
      EXPECT_EQ(state.moment_arm(m, c),
                listed ? full.moment_arm(m, c) : arms_before[static_cast<std::size_t>(m) * n + c]);
    }
  }
  EXPECT_NE(state.muscles[sol].tendon_force, before[sol].tendon_force);
}

TEST(Evaluation, ManyThreadsOnOneModelGiveTheSingleThreadedResults) {
  const Model& model = lower_limb();
  constexpr int kThreads = 4;
  constexpr int kPosesPerThread = 150;
  std::mt19937 rng(11);
  State pose(model);
  std::vector<std::vector<double>> poses;
  for (int p = 0; p < kThreads * kPosesPerThread; ++p) {
    random_pose(model, rng, pose);
    poses.push_back(pose.q);
  }
  // The reference, one pose after another on this thread.
  std::vector<State> reference(poses.size(), State(model));
  for (std::size_t p = 0; p < poses.size(); ++p) {
    reference[p].q = poses[p];
    evaluate_pose(model, reference[p]);
  }
  // Every thread evaluates its poses interleaved with the others', each with its
  // own State, twice over, and keeps what it got.
  std::vector<State> results(poses.size(), State(model));
  std::atomic<int> ready{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      State state(model);
      ready.fetch_add(1);
      while (ready.load() < kThreads) std::this_thread::yield();
      for (int round = 0; round < 2; ++round) {
        for (int i = 0; i < kPosesPerThread; ++i) {
          const std::size_t p = static_cast<std::size_t>(i) * kThreads + t;
          state.q = poses[p];
          evaluate_pose(model, state);
          if (round == 1) results[p] = state;
        }
      }
    });
  }
  for (std::thread& thread : threads) thread.join();
  int differences = 0;
  for (std::size_t p = 0; p < poses.size(); ++p) {
    ASSERT_EQ(results[p].q, reference[p].q);
    EXPECT_EQ(results[p].moment_arms, reference[p].moment_arms);
    for (std::size_t m = 0; m < model.muscles.size(); ++m) {
      if (!same_equilibrium(results[p].muscles[m], reference[p].muscles[m])) ++differences;
    }
    for (std::size_t s = 0; s < model.segments.size(); ++s) {
      EXPECT_EQ(results[p].segment_to_root[s].rotation, reference[p].segment_to_root[s].rotation);
      EXPECT_EQ(results[p].segment_to_root[s].translation,
                reference[p].segment_to_root[s].translation);
    }
  }
  EXPECT_EQ(differences, 0);
}

TEST(Evaluation, AMusclesMomentIsItsForceTimesItsMomentArm) {
  const Model& model = lower_limb();
  State state(model);
  std::mt19937 rng(21);
  bool saw_active = false, saw_passive = false;
  for (int p = 0; p < 20; ++p) {
    random_pose(model, rng, state);
    evaluate_pose(model, state);
    for (int m = 0; m < static_cast<int>(model.muscles.size()); ++m) {
      const MuscleTendonEquilibrium& e = state.muscles[m];
      if (e.active_fiber_force > 0) saw_active = true;
      if (e.passive_fiber_force > 0) saw_passive = true;
      for (int c = 0; c < static_cast<int>(model.coordinates.size()); ++c) {
        const double arm = state.moment_arm(m, c);
        EXPECT_EQ(muscle_moment(state, m, c), e.tendon_force * arm);
        EXPECT_EQ(muscle_moment(state, m, c, ForcePart::ActivePlusPassive), e.tendon_force * arm);
        EXPECT_EQ(muscle_moment(state, m, c, ForcePart::Active), e.active_tendon_force() * arm);
        EXPECT_EQ(muscle_moment(state, m, c, ForcePart::Passive), e.passive_tendon_force() * arm);
        EXPECT_NEAR(muscle_moment(state, m, c, ForcePart::Active) +
                        muscle_moment(state, m, c, ForcePart::Passive),
                    muscle_moment(state, m, c), 1e-9 * std::max(1.0, std::abs(e.tendon_force)));
      }
    }
  }
  EXPECT_TRUE(saw_active);
  EXPECT_TRUE(saw_passive);
}

TEST(Evaluation, TotalMomentWithADirectionCountsOnlyMembersOfThatSign) {
  const Model& model = lower_limb();
  State state(model);
  std::vector<int> all(model.muscles.size());
  for (std::size_t m = 0; m < all.size(); ++m) all[m] = static_cast<int>(m);
  std::mt19937 rng(33);
  for (int p = 0; p < 20; ++p) {
    random_pose(model, rng, state);
    evaluate_pose(model, state);
    for (int c = 0; c < static_cast<int>(model.coordinates.size()); ++c) {
      for (ForcePart part : {ForcePart::ActivePlusPassive, ForcePart::Active, ForcePart::Passive}) {
        double sum = 0, positive = 0, negative = 0;
        int positive_count = 0, negative_count = 0;
        for (int m : all) {
          const double full = muscle_moment(state, m, c);
          const double value = muscle_moment(state, m, c, part);
          sum += value;
          // Membership is by the sign of the full (active + passive) moment.
          if (full > 0) {
            positive += value;
            ++positive_count;
          }
          if (full < 0) {
            negative += value;
            ++negative_count;
          }
        }
        EXPECT_DOUBLE_EQ(total_moment(state, all, c, part), sum);
        EXPECT_DOUBLE_EQ(total_moment(state, all, c, part, +1), positive);
        EXPECT_DOUBLE_EQ(total_moment(state, all, c, part, -1), negative);
        EXPECT_NEAR(total_moment(state, all, c, part, +1) + total_moment(state, all, c, part, -1),
                    total_moment(state, all, c, part), 1e-9);
        if (part == ForcePart::ActivePlusPassive) {
          EXPECT_GE(total_moment(state, all, c, part, +1), 0.0);
          EXPECT_LE(total_moment(state, all, c, part, -1), 0.0);
        }
      }
    }
  }
  // The knee at 45 degrees of flexion: the extensors and flexors pull both ways.
  state = State(model);
  state.q[test::coordinate("knee_angle")] = degrees_to_radians(-45);
  evaluate_pose(model, state);
  const int knee = test::coordinate("knee_angle");
  EXPECT_GT(total_moment(state, all, knee, ForcePart::ActivePlusPassive, +1), 50.0);
  EXPECT_LT(total_moment(state, all, knee, ForcePart::ActivePlusPassive, -1), -50.0);
  EXPECT_EQ(total_moment(state, {}, knee), 0.0);
}

TEST(Evaluation, GroupDirectionsFollowTheModelsSignConventions) {
  const Model& model = lower_limb();
  struct Expected {
    const char* group;
    const char* coordinate;
    int sign;
  };
  const Expected expected[] = {
      {"hip_flex", "hip_flexion", +1},    {"hip_ext", "hip_flexion", -1},
      {"hip_add", "hip_adduction", +1},   {"hip_abd", "hip_adduction", -1},
      {"hip_inrot", "hip_rotation", +1},  {"hip_extrot", "hip_rotation", -1},
      {"knee_ext", "knee_angle", +1},     {"knee_bend", "knee_angle", -1},
      {"ankle_df", "ankle_angle", +1},    {"ankle_pf", "ankle_angle", -1},
      {"inverter", "subtalar_angle", +1}, {"everter", "subtalar_angle", -1},
  };
  State state(model);
  // Mid-range: the hip and knee a little flexed.
  state.q[test::coordinate("hip_flexion")] = degrees_to_radians(20);
  state.q[test::coordinate("knee_angle")] = degrees_to_radians(-20);
  evaluate_pose(model, state);
  for (const Expected& e : expected) {
    int coordinate = -7, sign = 0;
    ASSERT_TRUE(group_direction(model, e.group, coordinate, sign)) << e.group;
    EXPECT_EQ(coordinate, test::coordinate(e.coordinate)) << e.group;
    EXPECT_EQ(sign, e.sign) << e.group;
    // Physics agrees with the names: most of a group's members have moment arms
    // of the group's sign, and the group's moment in its direction is sizeable.
    const std::vector<int> members = test::group(e.group);
    int agreeing = 0;
    for (int m : members) {
      if (sign * state.moment_arm(m, coordinate) > 0) ++agreeing;
    }
    EXPECT_GE(agreeing * 4, static_cast<int>(members.size()) * 3)
        << e.group << ": " << agreeing << " of " << members.size();
    EXPECT_GT(sign * total_moment(state, members, coordinate, ForcePart::ActivePlusPassive, sign),
              1.0)
        << e.group;
  }
  int coordinate = 99, sign = 99;
  EXPECT_FALSE(group_direction(model, "hip_flexors", coordinate, sign));
  EXPECT_FALSE(group_direction(model, "", coordinate, sign));
  EXPECT_FALSE(group_direction(model, "HIP_FLEX", coordinate, sign));
  // A model without the coordinate a name stands for.
  Model renamed = model;
  renamed.coordinates[test::coordinate("knee_angle")].name = "knee";
  EXPECT_FALSE(group_direction(renamed, "knee_ext", coordinate, sign));
  EXPECT_TRUE(group_direction(renamed, "hip_ext", coordinate, sign));
}

TEST(Evaluation, EvaluationClampsTheCoordinatesToTheirRanges) {
  const Model& model = lower_limb();
  State state(model);
  const int knee = test::coordinate("knee_angle");
  state.q[knee] = degrees_to_radians(40);  // hyperextended beyond the range
  evaluate_pose(model, state);
  EXPECT_EQ(state.q[knee], model.coordinates[knee].range_max);
  State at_end(model);
  at_end.q[knee] = model.coordinates[knee].range_max;
  evaluate_pose(model, at_end);
  EXPECT_EQ(state.moment_arms, at_end.moment_arms);
}

TEST(Evaluation, APoseChangeDoesNotChangeTheModel) {
  const Model& model = lower_limb();
  const Model before = model;
  State state(model);
  std::mt19937 rng(77);
  for (int p = 0; p < 20; ++p) {
    random_pose(model, rng, state);
    evaluate_pose(model, state);
    evaluate_muscles(model, {0, 5, 10}, state);
  }
  SweepRequest request;
  request.coordinate = test::coordinate("knee_angle");
  request.from = degrees_to_radians(-90);
  request.to = 0;
  request.step = degrees_to_radians(5);
  request.muscles = test::group("knee_ext");
  (void)sweep(model, state, request);
  (void)parameter_change_for_force_drop(model, State(model), test::muscle("SOL"),
                                        MuscleParameter::TendonSlackLength, 0.05);
  EXPECT_TRUE(compare_models(before, model).empty());
  // The comparison does see a change.
  Model changed = model;
  changed.muscles[0].parameter(MuscleParameter::MaxForce) = 1.0;
  EXPECT_FALSE(compare_models(before, changed).empty());
}

}  // namespace
}  // namespace reconsim
