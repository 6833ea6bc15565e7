// Sweeps, grids, peaks and the force-drop sensitivity (sections 3.3, 4.6): each
// value is the one evaluate_pose gives at that pose; the sampling ends exactly at
// `to`; bad requests are refused; sums, grids and parameter changes agree with
// what they are made of.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <vector>

#include "common/ShippedModel.h"
#include "reconsim/model/MusclePath.h"
#include "reconsim/model/Sweep.h"
#include "reconsim/model/Units.h"

namespace reconsim {
namespace {

using test::coordinate;
using test::lower_limb;
using test::muscle;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// A pose away from the defaults, so that every coordinate matters.
State test_pose(const Model& model) {
  State pose(model);
  pose.q[coordinate("hip_flexion")] = degrees_to_radians(25);
  pose.q[coordinate("hip_adduction")] = degrees_to_radians(-5);
  pose.q[coordinate("hip_rotation")] = degrees_to_radians(7);
  pose.q[coordinate("knee_angle")] = degrees_to_radians(-30);
  pose.q[coordinate("ankle_angle")] = degrees_to_radians(10);
  pose.q[coordinate("subtalar_angle")] = degrees_to_radians(-4);
  pose.q[coordinate("mtp_angle")] = degrees_to_radians(12);
  return pose;
}

SweepRequest knee_request(Quantity quantity, std::vector<int> muscles) {
  SweepRequest r;
  r.coordinate = coordinate("knee_angle");
  r.from = degrees_to_radians(-90);
  r.to = 0;
  r.step = degrees_to_radians(7.3);  // not a divisor of the range
  r.quantity = quantity;
  r.muscles = std::move(muscles);
  return r;
}

const std::vector<int>& some_muscles() {
  static const std::vector<int> m = {muscle("RF"),     muscle("VASLAT"), muscle("BIFEMLH"),
                                     muscle("MEDGAS"), muscle("SOL"),    muscle("GMAX1"),
                                     muscle("SAR")};
  return m;
}

TEST(Sweep, EveryQuantityEqualsTheEvaluationAtTheSamePose) {
  const Model& model = lower_limb();
  const State pose = test_pose(model);
  for (int moment_coordinate : {-1, coordinate("hip_flexion"), coordinate("ankle_angle")}) {
    for (Quantity q : all_quantities()) {
      SweepRequest request = knee_request(q, some_muscles());
      request.moment_coordinate = moment_coordinate;
      const SweepResult result = sweep(model, pose, request);
      ASSERT_EQ(result.curves.size(), request.muscles.size());
      const int mc = moment_coordinate >= 0 ? moment_coordinate : request.coordinate;
      for (std::size_t i = 0; i < result.x.size(); ++i) {
        State state = pose;
        state.q[request.coordinate] = result.x[i];
        evaluate_pose(model, state);
        for (std::size_t m = 0; m < request.muscles.size(); ++m) {
          ASSERT_EQ(result.curves[m].size(), result.x.size());
          const double expected = quantity_value(state, request.muscles[m], q, mc);
          if (muscle_depends_on(model, request.muscles[m], request.coordinate, state)) {
            EXPECT_EQ(result.curves[m][i], expected)
                << to_string(q) << " of " << model.muscles[request.muscles[m]].name << " at "
                << result.x[i];
          } else {
            // Solved once for the whole sweep: exactly constant, and equal to a fresh
            // evaluation up to the rounding of the segments' placements.
            EXPECT_EQ(result.curves[m][i], result.curves[m][0]);
            EXPECT_NEAR(result.curves[m][i], expected, 1e-12 * std::abs(expected) + 1e-15)
                << to_string(q) << " of " << model.muscles[request.muscles[m]].name << " at "
                << result.x[i];
          }
        }
      }
    }
  }
}

TEST(Sweep, QuantitiesAreTheEquilibriumsNumbers) {
  const Model& model = lower_limb();
  State state = test_pose(model);
  evaluate_pose(model, state);
  const int knee = coordinate("knee_angle");
  for (int m = 0; m < static_cast<int>(model.muscles.size()); ++m) {
    const MuscleTendonEquilibrium& e = state.muscles[m];
    EXPECT_EQ(quantity_value(state, m, Quantity::MuscleTendonLength, knee), e.muscle_tendon_length);
    EXPECT_EQ(quantity_value(state, m, Quantity::FiberLength, knee), e.fiber_length);
    EXPECT_EQ(quantity_value(state, m, Quantity::NormalizedFiberLength, knee),
              e.normalized_fiber_length);
    EXPECT_EQ(quantity_value(state, m, Quantity::TendonStretch, knee), e.tendon_stretch);
    EXPECT_EQ(quantity_value(state, m, Quantity::TendonStrain, knee), e.tendon_strain);
    EXPECT_EQ(quantity_value(state, m, Quantity::TendonForce, knee), e.tendon_force);
    EXPECT_EQ(quantity_value(state, m, Quantity::ActiveForce, knee), e.active_tendon_force());
    EXPECT_EQ(quantity_value(state, m, Quantity::PassiveForce, knee), e.passive_tendon_force());
    EXPECT_EQ(quantity_value(state, m, Quantity::MomentArm, knee), state.moment_arm(m, knee));
    EXPECT_EQ(quantity_value(state, m, Quantity::Moment, knee), muscle_moment(state, m, knee));
    EXPECT_EQ(quantity_value(state, m, Quantity::ActiveMoment, knee),
              muscle_moment(state, m, knee, ForcePart::Active));
  }
}

TEST(Sweep, QuantityNamesRoundTrip) {
  EXPECT_EQ(all_quantities().size(), 11u);
  for (Quantity q : all_quantities()) {
    const auto parsed = parse_quantity(to_string(q));
    ASSERT_TRUE(parsed.has_value()) << to_string(q);
    EXPECT_EQ(*parsed, q);
  }
  EXPECT_EQ(std::string(to_string(Quantity::MomentArm)), "moment_arm");
  EXPECT_FALSE(parse_quantity("moment arm").has_value());
  EXPECT_FALSE(parse_quantity("").has_value());
}

TEST(Sweep, TheLastPointIsToEvenWhenTheRangeIsNotAMultipleOfTheStep) {
  const Model& model = lower_limb();
  const State pose(model);
  SweepRequest request = knee_request(Quantity::MuscleTendonLength, {muscle("RF")});
  // A multiple: 0, 0.25, ..., 1 (exact in binary).
  request.from = -1.0;
  request.to = 0.0;
  request.step = 0.25;
  SweepResult r = sweep(model, pose, request);
  EXPECT_EQ(r.x, (std::vector<double>{-1.0, -0.75, -0.5, -0.25, 0.0}));
  // Not a multiple: the last step is shorter.
  request.step = 0.3;
  r = sweep(model, pose, request);
  ASSERT_EQ(r.x.size(), 5u);
  EXPECT_EQ(r.x.back(), 0.0);
  EXPECT_NEAR(r.x[3], -0.1, 1e-15);
  // Degrees that do not divide exactly in binary, and many random requests.
  std::mt19937 rng(90);
  std::uniform_real_distribution<double> where(degrees_to_radians(-90), 0.0);
  std::uniform_int_distribution<int> count(1, 60);
  std::vector<std::array<double, 3>> cases = {
      {degrees_to_radians(-90), 0.0, degrees_to_radians(0.5)},
      {degrees_to_radians(-90), 0.0, degrees_to_radians(1)},
      {degrees_to_radians(-90), 0.0, degrees_to_radians(3)},
      {degrees_to_radians(-40), degrees_to_radians(33), degrees_to_radians(0.5)},
      {degrees_to_radians(-10), degrees_to_radians(120), degrees_to_radians(0.1)},
      {0.1, 0.7, 0.1},
      {-0.7, -0.1, 0.2},
      {0.0, 0.3, 0.1},
  };
  for (int i = 0; i < 300; ++i) {
    double a = where(rng), b = where(rng);
    if (a > b) std::swap(a, b);
    if (b - a < 1e-6) continue;
    // Steps that divide the range exactly (up to rounding), and arbitrary ones.
    const double step = (i % 2 == 0) ? (b - a) / count(rng) : (b - a) / (count(rng) + 0.37);
    cases.push_back({a, b, step});
  }
  for (const auto& [from, to, step] : cases) {
    request.from = from;
    request.to = to;
    request.step = step;
    r = sweep(model, pose, request);
    ASSERT_GE(r.x.size(), 2u);
    EXPECT_EQ(r.x.front(), from);
    EXPECT_EQ(r.x.back(), to) << "from " << from << " to " << to << " step " << step;
    for (std::size_t i = 0; i + 1 < r.x.size(); ++i) {
      EXPECT_LT(r.x[i], r.x[i + 1]) << i;
      EXPECT_LE(r.x[i + 1] - r.x[i], step * (1 + 1e-9));
    }
    for (std::size_t i = 0; i + 1 < r.x.size(); ++i) {
      EXPECT_NEAR(r.x[i], from + static_cast<double>(i) * step, 1e-12);
    }
    // No sliver of a step at the end: a step that divides the range gives
    // exactly (to - from) / step + 1 points.
    const double steps = (to - from) / step;
    EXPECT_EQ(r.x.size(), static_cast<std::size_t>(std::ceil(steps - 1e-6)) + 1)
        << "from " << from << " to " << to << " step " << step;
    ASSERT_EQ(r.curves[0].size(), r.x.size());
  }
}

TEST(Sweep, BadRequestsAreRefused) {
  const Model& model = lower_limb();
  const State pose(model);
  const SweepRequest good = knee_request(Quantity::Moment, {muscle("RF")});
  ASSERT_NO_THROW(sweep(model, pose, good));
  auto refused = [&](auto change, const char* what) {
    SweepRequest r = good;
    change(r);
    EXPECT_THROW(sweep(model, pose, r), std::invalid_argument) << what;
  };
  refused([](SweepRequest& r) { r.coordinate = -1; }, "coordinate -1");
  refused([&](SweepRequest& r) { r.coordinate = static_cast<int>(model.coordinates.size()); },
          "coordinate past the end");
  refused(
      [&](SweepRequest& r) { r.moment_coordinate = static_cast<int>(model.coordinates.size()); },
      "moment coordinate past the end");
  refused([](SweepRequest& r) { std::swap(r.from, r.to); }, "reversed range");
  refused([](SweepRequest& r) { r.step = 0; }, "step 0");
  refused([](SweepRequest& r) { r.step = -0.1; }, "negative step");
  refused([](SweepRequest& r) { r.step = kNaN; }, "NaN step");
  refused([](SweepRequest& r) { r.from = kNaN; }, "NaN from");
  refused([](SweepRequest& r) { r.to = kNaN; }, "NaN to");
  refused([](SweepRequest& r) { r.from = -kInf; }, "infinite from");
  refused([](SweepRequest& r) { r.step = kInf; }, "infinite step");
  refused([](SweepRequest& r) { r.muscles.clear(); }, "no muscles");
  refused([](SweepRequest& r) { r.muscles.push_back(-1); }, "muscle -1");
  refused([&](SweepRequest& r) { r.muscles.push_back(static_cast<int>(model.muscles.size())); },
          "muscle past the end");
  refused([](SweepRequest& r) { r.step = 1e-7; }, "too many points (1.6 million)");
  refused(
      [](SweepRequest& r) {
        r.from = -1e300;
        r.to = 1e300;
        r.step = 1.0;
      },
      "far too many points");
  // A pose made for another model.
  State other;
  other.q = {0.0, 0.0};
  EXPECT_THROW(sweep(model, other, good), std::invalid_argument);
  // Grids: the second coordinate must exist and differ, and its range is checked.
  const int ankle = coordinate("ankle_angle");
  EXPECT_NO_THROW(grid(model, pose, good, ankle, -0.5, 0.5, 0.25));
  EXPECT_THROW(grid(model, pose, good, good.coordinate, -0.5, 0.5, 0.25), std::invalid_argument);
  EXPECT_THROW(grid(model, pose, good, -1, -0.5, 0.5, 0.25), std::invalid_argument);
  EXPECT_THROW(grid(model, pose, good, 7, -0.5, 0.5, 0.25), std::invalid_argument);
  EXPECT_THROW(grid(model, pose, good, ankle, 0.5, -0.5, 0.25), std::invalid_argument);
  EXPECT_THROW(grid(model, pose, good, ankle, -0.5, 0.5, 0.0), std::invalid_argument);
  EXPECT_THROW(grid(model, pose, good, ankle, kNaN, 0.5, 0.25), std::invalid_argument);
  SweepRequest fine = good;
  fine.step = (fine.to - fine.from) / 2000;
  EXPECT_THROW(grid(model, pose, fine, ankle, -0.5, 0.5, 1.0 / 1000), std::invalid_argument)
      << "2001 x 1001 points";
  SweepRequest empty = good;
  empty.muscles.clear();
  EXPECT_THROW(grid(model, pose, empty, ankle, -0.5, 0.5, 0.25), std::invalid_argument);
}

TEST(Sweep, ASummedCurveIsTheSumOfTheMusclesCurves) {
  const Model& model = lower_limb();
  const State pose = test_pose(model);
  for (Quantity q : all_quantities()) {
    for (int direction : {0, +1, -1}) {
      SweepRequest each = knee_request(q, some_muscles());
      const SweepResult per_muscle = sweep(model, pose, each);
      // Membership in a direction goes by each muscle's full moment.
      SweepRequest moments = each;
      moments.quantity = Quantity::Moment;
      const SweepResult full = sweep(model, pose, moments);
      SweepRequest summed = each;
      summed.sum = true;
      summed.direction = direction;
      const SweepResult total = sweep(model, pose, summed);
      ASSERT_EQ(total.curves.size(), 1u);
      ASSERT_EQ(total.x, per_muscle.x);
      const bool directed =
          direction != 0 && (q == Quantity::Moment || q == Quantity::ActiveMoment);
      for (std::size_t i = 0; i < total.x.size(); ++i) {
        double expected = 0, scale = 0;
        for (std::size_t m = 0; m < each.muscles.size(); ++m) {
          if (directed && !(direction * full.curves[m][i] > 0)) continue;
          expected += per_muscle.curves[m][i];
          scale += std::abs(per_muscle.curves[m][i]);
        }
        EXPECT_NEAR(total.curves[0][i], expected, 1e-12 * std::max(1.0, scale))
            << to_string(q) << " direction " << direction << " at " << total.x[i];
        if (directed && q == Quantity::Moment) {
          EXPECT_GE(direction * total.curves[0][i], 0.0);
        }
      }
    }
  }
}

TEST(Sweep, AGridIsSweepsAtFixedValuesOfTheSecondCoordinate) {
  const Model& model = lower_limb();
  const State pose = test_pose(model);
  const int ankle = coordinate("ankle_angle");
  for (Quantity q : {Quantity::Moment, Quantity::TendonForce, Quantity::MomentArm}) {
    SweepRequest request = knee_request(
        q, {muscle("MEDGAS"), muscle("LATGAS"), muscle("SOL"), muscle("RF"), muscle("BIFEMSH")});
    request.step = degrees_to_radians(10);
    request.direction = q == Quantity::Moment ? -1 : 0;
    const GridResult g = grid(model, pose, request, ankle, degrees_to_radians(-40),
                              degrees_to_radians(33), degrees_to_radians(9));
    ASSERT_EQ(g.values.size(), g.x.size() * g.y.size());
    EXPECT_EQ(g.y.back(), degrees_to_radians(33));
    SweepRequest summed = request;
    summed.sum = true;
    for (std::size_t j = 0; j < g.y.size(); ++j) {
      State fixed = pose;
      fixed.q[ankle] = g.y[j];
      const SweepResult s = sweep(model, fixed, summed);
      ASSERT_EQ(s.x, g.x);
      for (std::size_t i = 0; i < g.x.size(); ++i) {
        // A sweep solves the muscles that do not span the swept knee once (SOL here),
        // so the two agree up to the rounding of the segments' placements.
        EXPECT_NEAR(g.values[i * g.y.size() + j], s.curves[0][i],
                    1e-12 * std::abs(s.curves[0][i]) + 1e-15)
            << to_string(q) << " at (" << g.x[i] << ", " << g.y[j] << ")";
      }
    }
  }
  // The gastrocnemius spans both joints: with the ankle dorsiflexed its force
  // changes with the knee, and with the knee extended it changes with the ankle.
  SweepRequest request = knee_request(Quantity::TendonForce, {muscle("MEDGAS")});
  request.from = degrees_to_radians(-60);
  request.step = degrees_to_radians(30);
  const GridResult g = grid(model, pose, request, ankle, degrees_to_radians(-10),
                            degrees_to_radians(30), degrees_to_radians(20));
  ASSERT_EQ(g.x.size(), 3u);
  ASSERT_EQ(g.y.size(), 3u);
  auto at = [&](std::size_t i, std::size_t j) { return g.values[i * g.y.size() + j]; };
  EXPECT_LT(at(0, 2), at(2, 2)) << "more force with the knee extended";
  EXPECT_LT(at(2, 0), at(2, 2)) << "more force with the ankle dorsiflexed";
}

TEST(Sweep, PeakOfFindsTheFirstLargestValue) {
  Peak p = peak_of({1, 2, 3, 4, 5}, {0.5, 3.0, -1.0, 3.0, 2.0});
  EXPECT_EQ(p.index, 1u);
  EXPECT_EQ(p.x, 2.0);
  EXPECT_EQ(p.value, 3.0);
  p = peak_of({-3, -2, -1}, {-5.0, -4.0, -4.5});
  EXPECT_EQ(p.index, 1u);
  EXPECT_EQ(p.x, -2.0);
  EXPECT_EQ(p.value, -4.0);
  p = peak_of({7}, {1.5});
  EXPECT_EQ(p.index, 0u);
  EXPECT_EQ(p.x, 7.0);
  p = peak_of({0, 1, 2}, {1.0, 1.0, 2.0});
  EXPECT_EQ(p.index, 2u);
  EXPECT_THROW(peak_of({}, {}), std::invalid_argument);
  EXPECT_THROW(peak_of({1, 2}, {1}), std::invalid_argument);
  // On a sweep: the rectus femoris' knee moment arm peaks where the curve is largest.
  const Model& model = lower_limb();
  SweepRequest request = knee_request(Quantity::MomentArm, {muscle("RF")});
  request.step = degrees_to_radians(1);
  const SweepResult r = sweep(model, State(model), request);
  const Peak rf = peak_of(r.x, r.curves[0]);
  for (double v : r.curves[0]) EXPECT_LE(v, rf.value);
  EXPECT_EQ(r.x[rf.index], rf.x);
  EXPECT_EQ(r.curves[0][rf.index], rf.value);
}

// The force of `muscle` at `pose` with one parameter set to `value`.
double force_with(const Model& model, const State& pose, int m, MuscleParameter parameter,
                  double value, ForcePart part = ForcePart::ActivePlusPassive) {
  Model changed = model;
  changed.muscles[m].parameter(parameter) = value;
  State state = pose;
  evaluate_pose(changed, state);
  const MuscleTendonEquilibrium& e = state.muscles[m];
  return part == ForcePart::Active    ? e.active_tendon_force()
         : part == ForcePart::Passive ? e.passive_tendon_force()
                                      : e.tendon_force;
}

TEST(Sweep, TheParameterChangeForAFivePercentForceDropLowersTheSoleusForceByFivePercent) {
  const Model& model = lower_limb();
  State pose(model);
  pose.q[coordinate("ankle_angle")] = 0.0;
  const int sol = muscle("SOL");
  for (MuscleParameter parameter :
       {MuscleParameter::TendonSlackLength, MuscleParameter::OptimalFiberLength}) {
    for (ForcePart part : {ForcePart::ActivePlusPassive, ForcePart::Active}) {
      const double original = model.parameter(sol, parameter);
      const double force = force_with(model, pose, sol, parameter, original, part);
      ASSERT_GT(force, 100.0);
      const std::optional<double> change =
          parameter_change_for_force_drop(model, pose, sol, parameter, 0.05, part);
      ASSERT_TRUE(change.has_value()) << to_string(parameter);
      EXPECT_NE(*change, 0.0);
      EXPECT_LT(std::abs(*change), 0.5 * original);
      const double lowered = force_with(model, pose, sol, parameter, original + *change, part);
      EXPECT_NEAR(lowered / force, 0.95, 1e-6) << to_string(parameter);
      // No smaller change, either way, lowers the force as much.
      for (int k = 1; k < 50; ++k) {
        const double smaller = std::abs(*change) * k / 50.0;
        for (double sign : {+1.0, -1.0}) {
          EXPECT_GT(force_with(model, pose, sol, parameter, original + sign * smaller, part),
                    0.95 * force * (1 - 1e-9))
              << to_string(parameter) << " changed by " << sign * smaller;
        }
      }
    }
  }
  // A 1 cm longer soleus tendon lowers its force by far more than 5 percent (Fig. 3.6):
  // the change found is a few millimetres.
  const std::optional<double> slack =
      parameter_change_for_force_drop(model, pose, sol, MuscleParameter::TendonSlackLength, 0.05);
  ASSERT_TRUE(slack.has_value());
  EXPECT_LT(std::abs(*slack), 0.01);
  EXPECT_GT(std::abs(*slack), 1e-4);
}

TEST(Sweep, TheParameterChangeSearchRefusesWhatItCannotDo) {
  const Model& model = lower_limb();
  const State pose(model);
  const int sol = muscle("SOL");
  EXPECT_THROW(parameter_change_for_force_drop(model, pose, sol, MuscleParameter::MaxForce, 0.05),
               std::invalid_argument);
  EXPECT_THROW(
      parameter_change_for_force_drop(model, pose, sol, MuscleParameter::PennationAngle, 0.05),
      std::invalid_argument);
  for (double fraction : {0.0, 1.0, -0.1, 1.5, kNaN}) {
    EXPECT_THROW(parameter_change_for_force_drop(model, pose, sol,
                                                 MuscleParameter::TendonSlackLength, fraction),
                 std::invalid_argument)
        << fraction;
  }
  EXPECT_THROW(
      parameter_change_for_force_drop(model, pose, -1, MuscleParameter::TendonSlackLength, 0.05),
      std::invalid_argument);
  EXPECT_THROW(parameter_change_for_force_drop(model, pose, static_cast<int>(model.muscles.size()),
                                               MuscleParameter::TendonSlackLength, 0.05),
               std::invalid_argument);
  // No force to lower: the tibialis anterior's passive force in plantarflexion is
  // there, but at full dorsiflexion it is slack.
  State dorsiflexed(model);
  dorsiflexed.q[coordinate("ankle_angle")] = degrees_to_radians(33);
  const int ta = muscle("TIBANT");
  ASSERT_EQ(force_with(model, dorsiflexed, ta, MuscleParameter::TendonSlackLength,
                       model.parameter(ta, MuscleParameter::TendonSlackLength), ForcePart::Passive),
            0.0);
  EXPECT_FALSE(parameter_change_for_force_drop(model, dorsiflexed, ta,
                                               MuscleParameter::TendonSlackLength, 0.05,
                                               ForcePart::Passive)
                   .has_value());
}


TEST(Sweep, MusclesDependOnTheCoordinatesOfTheJointsTheySpan) {
  const Model& model = lower_limb();
  const State state(model);
  const int hip = coordinate("hip_flexion"), knee = coordinate("knee_angle");
  const int ankle = coordinate("ankle_angle");
  EXPECT_FALSE(muscle_depends_on(model, muscle("SOL"), knee, state));
  EXPECT_FALSE(muscle_depends_on(model, muscle("SOL"), hip, state));
  EXPECT_TRUE(muscle_depends_on(model, muscle("SOL"), ankle, state));
  EXPECT_TRUE(muscle_depends_on(model, muscle("MEDGAS"), knee, state));
  EXPECT_TRUE(muscle_depends_on(model, muscle("RF"), hip, state));
  EXPECT_TRUE(muscle_depends_on(model, muscle("RF"), knee, state));  // through the patella
  EXPECT_FALSE(muscle_depends_on(model, muscle("VASINT"), hip, state));
  EXPECT_FALSE(muscle_depends_on(model, muscle("GMED1"), knee, state));
  // And its moment arms about what it does not span are exactly zero.
  State evaluated(model);
  evaluate_pose(model, evaluated);
  EXPECT_EQ(evaluated.moment_arm(muscle("SOL"), knee), 0.0);
  EXPECT_EQ(evaluated.moment_arm(muscle("GMED1"), ankle), 0.0);
  EXPECT_NE(evaluated.moment_arm(muscle("MEDGAS"), knee), 0.0);
}

}  // namespace
}  // namespace reconsim
