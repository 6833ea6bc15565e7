// The isometric muscle-tendon equilibrium (section 3.2.4, Figure 3.2): checked
// against the curves themselves at every muscle over each coordinate's range,
// and at the edges of the model (slack, far beyond the curves, no activation,
// rigid tendon, no pennation, no force).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "common/ShippedModel.h"
#include "reconsim/model/Kinematics.h"
#include "reconsim/model/MusclePath.h"
#include "reconsim/model/MuscleTendon.h"
#include "reconsim/model/Units.h"

namespace reconsim {
namespace {

using test::lower_limb;

std::string sci(double v) {
  std::ostringstream out;
  out.precision(6);
  out << v;
  return out.str();
}

// A curve's force: fibers and tendons only pull, so where a spline dips below zero
// the force is zero (as SIMM's Delp 1990 muscle clamps it).
double curve(const ScalarFunction* f, double x) {
  return f ? std::max(f->value(x), 0.0) : 0.0;
}

// Checks one equilibrium against the parameters' curves, computed here
// independently of the solver. Returns false (with failures added) when it fails.
bool check_equilibrium(const MuscleTendonParameters& p, double lmt,
                       const MuscleTendonEquilibrium& e, const std::string& where) {
  const double f0 = p.max_force;
  const double width = p.optimal_fiber_length * std::sin(p.pennation_angle);
  const double cos_alpha = std::cos(e.pennation_angle);
  bool ok = true;
  auto expect = [&](bool condition, const std::string& what) {
    if (!condition) {
      ADD_FAILURE() << where << ": " << what;
      ok = false;
    }
  };
  for (double v : {e.muscle_tendon_length, e.fiber_length, e.normalized_fiber_length,
                   e.pennation_angle, e.tendon_length, e.tendon_stretch, e.tendon_strain,
                   e.tendon_force, e.active_fiber_force, e.passive_fiber_force}) {
    expect(std::isfinite(v), "a value is not finite");
  }
  if (!ok) return false;
  expect(e.muscle_tendon_length == lmt, "lMT is not the one given");
  expect(e.fiber_length >= 0 && e.tendon_length >= 0, "a negative length");
  expect(e.pennation_angle >= 0 && e.pennation_angle <= kPi / 2 + 1e-15,
         "pennation outside [0, 90] degrees");
  // Geometry: lMT = lT + lM cos(alpha), and constant thickness lM sin(alpha) = l0M sin(alpha0).
  // 1e-12 m at the lengths of a body; relative to lMT at lengths far beyond.
  const double geometry_tolerance = 1e-12 * std::max(1.0, lmt);
  expect(std::abs(e.tendon_length + e.fiber_length * cos_alpha - lmt) <= geometry_tolerance,
         "lMT != lT + lM cos(alpha): off by " +
             sci(e.tendon_length + e.fiber_length * cos_alpha - lmt) + " m");
  expect(std::abs(e.fiber_length * std::sin(e.pennation_angle) - width) <= geometry_tolerance,
         "lM sin(alpha) != l0M sin(alpha0): off by " +
             sci(e.fiber_length * std::sin(e.pennation_angle) - width) + " m");
  expect(std::abs(e.normalized_fiber_length * p.optimal_fiber_length - e.fiber_length) <=
             1e-15 * std::max(1.0, e.fiber_length) + 1e-16,
         "normalized fiber length is not lM / l0M");
  const double stretch = e.tendon_length - p.tendon_slack_length;
  expect(std::abs(e.tendon_stretch - stretch) <= 1e-15, "tendon stretch is not lT - lsT");
  expect(std::abs(e.tendon_strain - stretch / p.tendon_slack_length) <= 1e-13,
         "tendon strain is not (lT - lsT) / lsT");
  if (e.slack) {
    expect(lmt <= p.tendon_slack_length, "slack although lMT > lsT");
    expect(e.tendon_force == 0 && e.active_fiber_force == 0 && e.passive_fiber_force == 0,
           "a slack muscle-tendon unit carries force");
    return ok;
  }
  // The fibers' forces from the curves at the fiber length found.
  const double normalized = e.fiber_length / p.optimal_fiber_length;
  const double active =
      std::clamp(p.activation, 0.0, 1.0) * f0 * curve(p.active_force_length, normalized);
  const double passive = f0 * curve(p.passive_force_length, normalized);
  const double tolerance = std::max(1e-8 * f0, 1e-6);
  expect(std::abs(e.active_fiber_force - active) <= 1e-12 * std::max(f0, 1.0),
         "active fiber force is not a F0M fA(lM / l0M)");
  expect(std::abs(e.passive_fiber_force - passive) <= 1e-12 * std::max(f0, 1.0),
         "passive fiber force is not F0M fP(lM / l0M)");
  const double fiber_side = (active + passive) * cos_alpha;
  expect(std::abs(e.tendon_force - fiber_side) <= tolerance,
         "tendon force is not (active + passive) cos(alpha)");
  expect(std::abs(e.active_tendon_force() + e.passive_tendon_force() - e.tendon_force) <=
             1e-9 * std::max(f0, 1.0),
         "the active and passive parts do not add up to the tendon force");
  if (p.tendon_force_length) {
    // Equilibrium (7): FT(strain) F0M = FM cos(alpha), the tendon's force taken
    // from the tendon curve at the strain the lengths give.
    const double tendon_side =
        f0 *
        curve(p.tendon_force_length,
              (lmt - e.fiber_length * cos_alpha - p.tendon_slack_length) / p.tendon_slack_length);
    expect(
        std::abs(tendon_side - fiber_side) <= tolerance,
        "not in equilibrium: tendon " + sci(tendon_side) + " N, fibers " + sci(fiber_side) + " N");
  } else {
    expect(e.tendon_length == p.tendon_slack_length, "a rigid tendon is not at its slack length");
  }
  return ok;
}

struct GridStatistics {
  long solves = 0;
  long iterations = 0;
  long failures = 0;
  long iterated_solves = 0;  // those that needed the Newton iteration at all
  long max_iterations = 0;
};

void solve_and_check(const Model& model, int m, const State& state, GridStatistics& stats,
                     const char* where) {
  const MuscleTendonParameters p = MuscleTendonParameters::of(model, m);
  const double lmt = muscle_tendon_length(model, m, state);
  const MuscleTendonEquilibrium e = solve_isometric(p, lmt);
  ++stats.solves;
  stats.iterations += e.iterations;
  if (e.iterations > 0) ++stats.iterated_solves;
  stats.max_iterations = std::max<long>(stats.max_iterations, e.iterations);
  if (stats.failures < 20 &&
      !check_equilibrium(p, lmt, e, std::string(where) + ", muscle " + model.muscles[m].name)) {
    ++stats.failures;
  }
}

TEST(MuscleTendon, EveryMuscleIsInEquilibriumOverEachCoordinatesRange) {
  const Model& model = lower_limb();
  const State neutral(model);
  State state(model);
  GridStatistics stats;
  constexpr int kSamples = 121;
  for (std::size_t c = 0; c < model.coordinates.size(); ++c) {
    const Coordinate& coordinate = model.coordinates[c];
    for (int i = 0; i < kSamples; ++i) {
      state.q = neutral.q;
      state.q[c] =
          coordinate.range_min + (coordinate.range_max - coordinate.range_min) * i / (kSamples - 1);
      update_kinematics(model, state);
      const std::string where = coordinate.name + " = " + std::to_string(state.q[c]);
      for (int m = 0; m < static_cast<int>(model.muscles.size()); ++m) {
        solve_and_check(model, m, state, stats, where.c_str());
      }
    }
  }
  EXPECT_EQ(stats.failures, 0);
  const double mean = static_cast<double>(stats.iterations) / stats.solves;
  // Most solves iterate; the rest are slack or carry no fiber force at slack.
  ASSERT_GT(stats.iterated_solves, stats.solves / 2);
  const double mean_iterated = static_cast<double>(stats.iterations) / stats.iterated_solves;
  RecordProperty("mean_iterations", sci(mean));
  RecordProperty("mean_iterations_of_iterated_solves", sci(mean_iterated));
  // "This algorithm converges on a solution within about four iterations" (3.2.4);
  // Newton on the exact slopes does (about 3.2 here); a wrong slope makes it ~5.
  EXPECT_LE(mean, 4.0);
  EXPECT_LE(mean_iterated, 4.0);
  EXPECT_LE(stats.max_iterations, 60);
}

TEST(MuscleTendon, EveryMuscleIsInEquilibriumAtCombinedPoses) {
  const Model& model = lower_limb();
  State state(model);
  GridStatistics stats;
  const int hip = test::coordinate("hip_flexion");
  const int knee = test::coordinate("knee_angle");
  const int ankle = test::coordinate("ankle_angle");
  // The corners and middle of the hip-knee-ankle box, then random poses.
  for (double h : {-10.0, 45.0, 120.0}) {
    for (double k : {-90.0, -45.0, 0.0}) {
      for (double a : {-40.0, 0.0, 33.0}) {
        state.q = State(model).q;
        state.q[hip] = degrees_to_radians(h);
        state.q[knee] = degrees_to_radians(k);
        state.q[ankle] = degrees_to_radians(a);
        update_kinematics(model, state);
        for (int m = 0; m < static_cast<int>(model.muscles.size()); ++m) {
          solve_and_check(model, m, state, stats, "box corner");
        }
      }
    }
  }
  std::mt19937 rng(1990);
  for (int p = 0; p < 100; ++p) {
    for (std::size_t c = 0; c < model.coordinates.size(); ++c) {
      std::uniform_real_distribution<double> u(model.coordinates[c].range_min,
                                               model.coordinates[c].range_max);
      state.q[c] = u(rng);
    }
    update_kinematics(model, state);
    for (int m = 0; m < static_cast<int>(model.muscles.size()); ++m) {
      solve_and_check(model, m, state, stats, ("random pose " + std::to_string(p)).c_str());
    }
  }
  EXPECT_EQ(stats.failures, 0);
  EXPECT_LE(static_cast<double>(stats.iterations) / stats.solves, 6.0);
}

TEST(MuscleTendon, EquilibriumHoldsFromSlackToFarBeyondTheCurves) {
  // One muscle's lMT swept from well below its slack length to lengths no pose
  // reaches, at several activations: always finite and in equilibrium.
  const Model& model = lower_limb();
  GridStatistics stats;
  for (const char* name : {"SOL", "SOLSTIF", "GMAX1", "RF", "VASLAT", "TIBANT", "GRA"}) {
    MuscleTendonParameters p = MuscleTendonParameters::of(model, test::muscle(name));
    const double shortest = 0.5 * p.tendon_slack_length;
    const double longest = p.tendon_slack_length * 1.2 + 2.5 * p.optimal_fiber_length;
    for (double a : {0.0, 0.01, 0.5, 1.0}) {
      p.activation = a;
      for (int i = 0; i <= 400; ++i) {
        const double lmt = shortest + (longest - shortest) * i / 400;
        const MuscleTendonEquilibrium e = solve_isometric(p, lmt);
        ++stats.solves;
        stats.iterations += e.iterations;
        if (stats.failures < 20 &&
            !check_equilibrium(
                p, lmt, e,
                std::string(name) + " a=" + std::to_string(a) + " lMT=" + std::to_string(lmt))) {
          ++stats.failures;
        }
      }
    }
  }
  EXPECT_EQ(stats.failures, 0);
}

MuscleTendonParameters soleus() {
  return MuscleTendonParameters::of(lower_limb(), test::muscle("SOL"));
}

TEST(MuscleTendon, ShorterThanTheTendonSlackLengthIsSlack) {
  const MuscleTendonParameters p = soleus();
  ASSERT_GT(p.pennation_angle, 0);
  for (double lmt :
       {0.0, 0.3 * p.tendon_slack_length, 0.999 * p.tendon_slack_length, p.tendon_slack_length}) {
    const MuscleTendonEquilibrium e = solve_isometric(p, lmt);
    EXPECT_TRUE(e.slack) << lmt;
    EXPECT_EQ(e.tendon_force, 0.0) << lmt;
    EXPECT_EQ(e.active_fiber_force, 0.0) << lmt;
    EXPECT_EQ(e.passive_fiber_force, 0.0) << lmt;
    check_equilibrium(p, lmt, e, "slack at " + std::to_string(lmt));
  }
  // Just longer than slack: not slack, and the force is small (continuity).
  const MuscleTendonEquilibrium e = solve_isometric(p, p.tendon_slack_length * (1 + 1e-9));
  EXPECT_FALSE(e.slack);
  EXPECT_LT(e.tendon_force, 1e-3 * p.max_force);
}

TEST(MuscleTendon, FarBeyondTheCurvesStaysFiniteAndTheForceIsLarge) {
  MuscleTendonParameters p = soleus();
  ASSERT_NE(p.passive_force_length, nullptr);
  const double last_knot = p.passive_force_length->x().back();
  for (double a : {1.0, 0.0}) {
    p.activation = a;
    // Fibers stretched past the passive curve's last knot (5 l0M): the passive
    // force, near its plateau of 2 F0M, holds the tendon taut.
    for (double fibers : {6.0, 8.0, 10.0}) {
      const double lmt = p.tendon_slack_length + fibers * p.optimal_fiber_length;
      const MuscleTendonEquilibrium e = solve_isometric(p, lmt);
      EXPECT_FALSE(e.slack);
      check_equilibrium(p, lmt, e, "long lMT " + std::to_string(lmt));
      EXPECT_GT(e.normalized_fiber_length, last_knot) << lmt;
      EXPECT_GT(e.tendon_force, 1.5 * p.max_force) << lmt;
      EXPECT_GT(e.tendon_strain, 0.04) << lmt;
    }
    // Lengths no body reaches, where the curves' linear extrapolation has long
    // left their knots: finite, in equilibrium, never a negative force.
    for (double factor : {100.0, 1e4, 1e8}) {
      const double lmt = factor * (p.tendon_slack_length + p.optimal_fiber_length);
      const MuscleTendonEquilibrium e = solve_isometric(p, lmt);
      check_equilibrium(p, lmt, e, "very long lMT " + std::to_string(lmt));
      EXPECT_GE(e.tendon_force, 0.0) << lmt;
      EXPECT_GE(e.passive_fiber_force, 0.0) << lmt;
      EXPECT_GE(e.active_fiber_force, 0.0) << lmt;
    }
  }
  // Infinite or NaN lengths do not hang or crash.
  (void)solve_isometric(p, std::numeric_limits<double>::infinity());
  (void)solve_isometric(p, std::numeric_limits<double>::quiet_NaN());
}

TEST(MuscleTendon, ATendonCurveThatFallsBackToZeroStillFindsTheEquilibriumNearSlack) {
  // SOLSTIF's tendon spline (Appendix A) overshoots below zero between its last
  // two knots (strain 0.013 and 9.2): at full pennation the tendon carries
  // nothing. The equilibrium is the one reached by stretching the tendon from
  // slack, at a small strain on the curve's rising part.
  const MuscleTendonParameters stiff =
      MuscleTendonParameters::of(lower_limb(), test::muscle("SOLSTIF"));
  ASSERT_LT(stiff.tendon_force_length->value(0.5), 0.0) << "the curve is expected to overshoot";
  for (int i = 0; i <= 40; ++i) {
    const double lmt =
        stiff.tendon_slack_length + stiff.optimal_fiber_length * (0.5 + 1.0 * i / 40);
    const MuscleTendonEquilibrium e = solve_isometric(stiff, lmt);
    check_equilibrium(stiff, lmt, e, "SOLSTIF lMT " + std::to_string(lmt));
    EXPECT_GT(e.tendon_force, 0.3 * stiff.max_force) << lmt;
    EXPECT_GT(e.tendon_strain, 0.0) << lmt;
    EXPECT_LT(e.tendon_strain, 0.013) << lmt;
  }
}

TEST(MuscleTendon, ZeroActivationLeavesOnlyThePassiveForce) {
  MuscleTendonParameters p = soleus();
  p.activation = 0.0;
  bool stretched = false;
  for (int i = 0; i <= 100; ++i) {
    const double lmt = p.tendon_slack_length + p.optimal_fiber_length * (0.5 + 1.5 * i / 100);
    const MuscleTendonEquilibrium e = solve_isometric(p, lmt);
    check_equilibrium(p, lmt, e, "a = 0");
    EXPECT_EQ(e.active_fiber_force, 0.0);
    EXPECT_EQ(e.active_tendon_force(), 0.0);
    EXPECT_NEAR(e.tendon_force, e.passive_tendon_force(), 1e-9 * p.max_force);
    if (e.passive_fiber_force > 0.1 * p.max_force) stretched = true;
  }
  EXPECT_TRUE(stretched) << "the sweep should reach the passive curve";
}

TEST(MuscleTendon, HalfActivationHalvesTheActiveForceAtAFiberLength) {
  MuscleTendonParameters p = soleus();
  const ScalarFunction* fa = p.active_force_length;
  ASSERT_NE(fa, nullptr);
  for (int i = 0; i <= 40; ++i) {
    const double lmt = p.tendon_slack_length + p.optimal_fiber_length * (0.6 + 0.8 * i / 40);
    p.activation = 0.5;
    const MuscleTendonEquilibrium half = solve_isometric(p, lmt);
    check_equilibrium(p, lmt, half, "a = 0.5");
    // At the fiber length found, the active force is half the curve's.
    EXPECT_NEAR(half.active_fiber_force,
                0.5 * p.max_force * fa->value(half.normalized_fiber_length), 1e-12 * p.max_force);
    p.activation = 1.0;
    const MuscleTendonEquilibrium full = solve_isometric(p, lmt);
    // Less activation lets the elastic tendon shorten: the fibers are longer.
    if (full.tendon_force > 1e-6 * p.max_force) {
      EXPECT_GE(half.fiber_length, full.fiber_length - 1e-12) << lmt;
      EXPECT_LT(half.tendon_force, full.tendon_force) << lmt;
    }
  }
  // With a rigid tendon the fiber length is fixed by lMT, so the active force halves exactly.
  p.tendon_force_length = nullptr;
  const double lmt = p.tendon_slack_length + p.optimal_fiber_length * 0.95;
  p.activation = 1.0;
  const MuscleTendonEquilibrium full = solve_isometric(p, lmt);
  p.activation = 0.5;
  const MuscleTendonEquilibrium half = solve_isometric(p, lmt);
  EXPECT_EQ(half.fiber_length, full.fiber_length);
  EXPECT_GT(full.active_fiber_force, 0.5 * p.max_force);
  EXPECT_NEAR(half.active_fiber_force, 0.5 * full.active_fiber_force, 1e-12 * p.max_force);
  EXPECT_EQ(half.passive_fiber_force, full.passive_fiber_force);
}

TEST(MuscleTendon, ActivationOutsideZeroToOneIsClamped) {
  MuscleTendonParameters p = soleus();
  const double lmt = p.tendon_slack_length + p.optimal_fiber_length;
  p.activation = 1.0;
  const MuscleTendonEquilibrium one = solve_isometric(p, lmt);
  p.activation = 1.7;
  EXPECT_EQ(solve_isometric(p, lmt).tendon_force, one.tendon_force);
  p.activation = 0.0;
  const MuscleTendonEquilibrium zero = solve_isometric(p, lmt);
  p.activation = -0.3;
  EXPECT_EQ(solve_isometric(p, lmt).tendon_force, zero.tendon_force);
}

TEST(MuscleTendon, WithoutATendonCurveTheTendonIsRigid) {
  MuscleTendonParameters p = soleus();
  p.tendon_force_length = nullptr;
  for (int i = 0; i <= 50; ++i) {
    const double lmt = p.tendon_slack_length + p.optimal_fiber_length * (0.3 + 1.5 * i / 50);
    const MuscleTendonEquilibrium e = solve_isometric(p, lmt);
    check_equilibrium(p, lmt, e, "rigid tendon");
    EXPECT_FALSE(e.slack);
    EXPECT_EQ(e.tendon_length, p.tendon_slack_length);
    EXPECT_EQ(e.tendon_stretch, 0.0);
    EXPECT_EQ(e.tendon_strain, 0.0);
  }
}

TEST(MuscleTendon, WithoutPennationTheFibersRunAlongTheTendon) {
  MuscleTendonParameters p = soleus();
  p.pennation_angle = 0.0;
  GridStatistics stats;
  for (int i = 0; i <= 100; ++i) {
    const double lmt = p.tendon_slack_length + p.optimal_fiber_length * (0.2 + 1.6 * i / 100);
    const MuscleTendonEquilibrium e = solve_isometric(p, lmt);
    check_equilibrium(p, lmt, e, "no pennation");
    EXPECT_EQ(e.pennation_angle, 0.0);
    EXPECT_NEAR(e.tendon_length + e.fiber_length, lmt, 1e-15);
    stats.iterations += e.iterations;
    ++stats.solves;
  }
  EXPECT_LE(static_cast<double>(stats.iterations) / stats.solves, 6.0);
}

TEST(MuscleTendon, PennationGrowsAsTheFibersShorten) {
  const MuscleTendonParameters p = soleus();
  double previous_length = 0, previous_angle = kPi;
  for (int i = 0; i <= 50; ++i) {
    const double lmt = p.tendon_slack_length * 1.01 + p.optimal_fiber_length * (0.5 + 1.0 * i / 50);
    const MuscleTendonEquilibrium e = solve_isometric(p, lmt);
    EXPECT_GT(e.fiber_length, previous_length);
    EXPECT_LT(e.pennation_angle, previous_angle);
    previous_length = e.fiber_length;
    previous_angle = e.pennation_angle;
  }
  // At the optimal fiber length the pennation is alpha0.
  MuscleTendonParameters rigid = p;
  rigid.tendon_force_length = nullptr;
  const double lmt = p.tendon_slack_length + p.optimal_fiber_length * std::cos(p.pennation_angle);
  const MuscleTendonEquilibrium e = solve_isometric(rigid, lmt);
  EXPECT_NEAR(e.fiber_length, p.optimal_fiber_length, 1e-15);
  EXPECT_NEAR(e.pennation_angle, p.pennation_angle, 1e-12);
}

TEST(MuscleTendon, ZeroMaxForceGivesNoForceAndFiniteLengths) {
  MuscleTendonParameters p = soleus();
  p.max_force = 0.0;
  for (int i = 0; i <= 50; ++i) {
    const double lmt = p.tendon_slack_length * 0.9 + p.optimal_fiber_length * (2.0 * i / 50);
    const MuscleTendonEquilibrium e = solve_isometric(p, lmt);
    check_equilibrium(p, lmt, e, "max_force 0");
    EXPECT_EQ(e.tendon_force, 0.0);
    EXPECT_EQ(e.active_fiber_force, 0.0);
    EXPECT_EQ(e.passive_fiber_force, 0.0);
  }
  // The lengths are those of the normalized problem, which does not depend on F0M.
  MuscleTendonParameters q = soleus();
  const double lmt = q.tendon_slack_length + q.optimal_fiber_length;
  EXPECT_EQ(solve_isometric(p, lmt).fiber_length, solve_isometric(q, lmt).fiber_length);
}

TEST(MuscleTendon, AStifferTendonStretchesLess) {
  // SOLSTIF is the soleus with a tendon 100 times stiffer (Appendix A).
  const Model& model = test::lower_limb();
  const MuscleTendonParameters sol = MuscleTendonParameters::of(model, test::muscle("SOL"));
  const MuscleTendonParameters stiff = MuscleTendonParameters::of(model, test::muscle("SOLSTIF"));
  ASSERT_NE(stiff.tendon_force_length, sol.tendon_force_length);
  const double lmt = sol.tendon_slack_length + sol.optimal_fiber_length;
  const MuscleTendonEquilibrium a = solve_isometric(sol, lmt);
  const MuscleTendonEquilibrium b = solve_isometric(stiff, lmt);
  ASSERT_GT(a.tendon_force, 0.1 * sol.max_force);
  EXPECT_LT(b.tendon_stretch, a.tendon_stretch);
  EXPECT_GT(b.tendon_stretch, 0.0);
}

}  // namespace
}  // namespace reconsim

// The solver's start from a muscle's sampled equilibria (EquilibriumGuess): the
// same equilibrium, found in fewer steps, from any length and any table.
namespace reconsim {
namespace {

TEST(EquilibriumGuess, StartingFromTheGuessGivesAnEquilibriumInFewerSteps) {
  const Model& model = test::lower_limb();
  GridStatistics with, without;
  for (int m = 0; m < static_cast<int>(model.muscles.size()); ++m) {
    const MuscleTendonParameters p = MuscleTendonParameters::of(model, m);
    EquilibriumGuess guess;
    guess.build(p);
    ASSERT_TRUE(guess.built_for(p));
    const double shortest = 0.5 * p.tendon_slack_length;
    const double longest = p.tendon_slack_length + 3.5 * p.optimal_fiber_length;
    for (int i = 0; i <= 300; ++i) {
      // Lengths between the table's samples, not on them.
      const double lmt = shortest + (longest - shortest) * (i + 0.37) / 300;
      const MuscleTendonEquilibrium e = solve_isometric(p, lmt, &guess);
      const MuscleTendonEquilibrium plain = solve_isometric(p, lmt);
      ++with.solves;
      ++without.solves;
      with.iterations += e.iterations;
      without.iterations += plain.iterations;
      if (with.failures < 20 &&
          !check_equilibrium(p, lmt, e, model.muscles[m].name + " lMT=" + sci(lmt))) {
        ++with.failures;
      }
      // The same root: forces agree to the solver's tolerance.
      EXPECT_NEAR(e.tendon_force, plain.tendon_force, 1e-9 * p.max_force + 1e-12)
          << model.muscles[m].name << " lMT=" << sci(lmt);
    }
  }
  EXPECT_EQ(with.failures, 0);
  // Fewer Newton steps on average: the point of the table.
  EXPECT_LT(with.iterations, 0.7 * without.iterations)
      << with.iterations << " vs " << without.iterations;
}

TEST(EquilibriumGuess, AGuessForOtherParametersIsOnlyAWorseStart) {
  // A table built for one muscle used for another (what a stale table would be)
  // still ends in that muscle's equilibrium.
  const Model& model = test::lower_limb();
  const MuscleTendonParameters sol = MuscleTendonParameters::of(model, test::muscle("SOL"));
  const MuscleTendonParameters rf = MuscleTendonParameters::of(model, test::muscle("RF"));
  EquilibriumGuess wrong;
  wrong.build(rf);
  EXPECT_FALSE(wrong.built_for(sol));
  int failures = 0;
  for (int i = 0; i <= 200; ++i) {
    const double lmt = sol.tendon_slack_length + 2.0 * sol.optimal_fiber_length * i / 200;
    const MuscleTendonEquilibrium e = solve_isometric(sol, lmt, &wrong);
    if (failures < 10 && !check_equilibrium(sol, lmt, e, "SOL lMT=" + sci(lmt))) ++failures;
  }
  EXPECT_EQ(failures, 0);
}

TEST(EquilibriumGuess, ATableKnowsTheParametersItWasBuiltFor) {
  MuscleTendonParameters p = MuscleTendonParameters::of(test::lower_limb(), test::muscle("SOL"));
  EquilibriumGuess guess;
  EXPECT_FALSE(guess.built_for(p));
  guess.build(p);
  EXPECT_TRUE(guess.built_for(p));
  for (auto change : {+[](MuscleTendonParameters& q) { q.tendon_slack_length *= 1.01; },
                      +[](MuscleTendonParameters& q) { q.optimal_fiber_length *= 1.01; },
                      +[](MuscleTendonParameters& q) { q.pennation_angle += 0.01; },
                      +[](MuscleTendonParameters& q) { q.activation = 0.5; },
                      +[](MuscleTendonParameters& q) { q.passive_force_length = nullptr; }}) {
    MuscleTendonParameters changed = p;
    change(changed);
    EXPECT_FALSE(guess.built_for(changed));
  }
  // The peak force only scales the forces: the same table serves.
  MuscleTendonParameters stronger = p;
  stronger.max_force *= 2;
  EXPECT_TRUE(guess.built_for(stronger));
}

TEST(EquilibriumGuess, AStateRebuildsAMusclesGuessWhenItsParametersChange) {
  // The state's table follows the model: after a tendon change, the evaluation
  // equals that of a fresh state on the changed model, bit for bit.
  Model model = test::lower_limb();
  State kept(model);
  evaluate_pose(model, kept);
  const int sol = test::muscle("SOL");
  model.muscles[sol].parameter(MuscleParameter::TendonSlackLength) =
      model.parameter(sol, MuscleParameter::TendonSlackLength) + 0.01;
  evaluate_pose(model, kept);
  State fresh(model);
  evaluate_pose(model, fresh);
  EXPECT_EQ(kept.muscles[sol].tendon_force, fresh.muscles[sol].tendon_force);
  EXPECT_EQ(kept.muscles[sol].fiber_length, fresh.muscles[sol].fiber_length);
}

}  // namespace
}  // namespace reconsim
