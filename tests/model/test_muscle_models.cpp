// The muscle models with curves of their own (core/model/muscles): each curve
// against the properties that define it (values and slopes where its parameters
// put them, continuity where its pieces join), and each model's equilibrium
// against its own curves at random lengths and activations.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "reconsim/model/MuscleTendon.h"
#include "reconsim/model/muscles/MillardCurves.h"
#include "reconsim/model/muscles/Millard2012Muscle.h"
#include "reconsim/model/muscles/MuscleModel.h"
#include "reconsim/model/muscles/Thelen2003Muscle.h"

namespace reconsim {
namespace {

// The slope by central differences, away from the curve's joins.
double fd_slope(const QuinticBezierCurve& c, double x, double h = 1e-6) {
  return (c.value(x + h) - c.value(x - h)) / (2 * h);
}

// Value and slope agree from both sides of every join of pieces, and the
// analytic slope is the slope of the values everywhere.
void expect_smooth(const QuinticBezierCurve& c, const std::string& what) {
  for (std::size_t i = 1; i < c.pieces().size(); ++i) {
    const double x = c.pieces()[i].x[0];
    EXPECT_EQ(c.pieces()[i - 1].x[5], x) << what;
    EXPECT_EQ(c.pieces()[i - 1].y[5], c.pieces()[i].y[0]) << what;
    const double d = 1e-9;
    EXPECT_NEAR(c.value(x - d), c.value(x + d), 1e-7) << what << " at " << x;
    EXPECT_NEAR(c.slope(x - d), c.slope(x + d), 1e-5) << what << " at " << x;
  }
  const double from = c.x_begin() - 0.1, to = c.x_end() + 0.1;
  for (int i = 0; i <= 400; ++i) {
    const double x = from + (to - from) * (i + 0.37) / 400.0;
    EXPECT_NEAR(c.slope(x), fd_slope(c, x), 1e-5 * std::max(1.0, std::abs(c.slope(x))))
        << what << " at " << x;
  }
}

TEST(QuinticBezierCurve, ACornerRunsFromItsEndsAlongItsTwoLines) {
  const auto piece = QuinticBezierCurve::corner(0.0, 0.0, 0.5, 2.0, 3.0, 4.0, 0.7);
  const QuinticBezierCurve c({piece}, 0.5, 4.0);
  EXPECT_EQ(c.value(0.0), 0.0);
  EXPECT_NEAR(c.value(2.0), 3.0, 1e-15);
  EXPECT_NEAR(c.slope(0.0), 0.5, 1e-12);
  EXPECT_NEAR(c.slope(2.0), 4.0, 1e-12);
  // Beyond the ends: the two lines.
  EXPECT_NEAR(c.value(-1.0), -0.5, 1e-15);
  EXPECT_NEAR(c.value(3.0), 7.0, 1e-14);
  // u solves x(u) = x to the last bits.
  for (double x = 0.01; x < 2.0; x += 0.0173) {
    const double u = QuinticBezierCurve::solve_u(piece, x);
    EXPECT_NEAR(QuinticBezierCurve::bezier(piece.x, u), x, 4 * 2.2e-16 * 2.0);
  }
  expect_smooth(c, "corner");
}

TEST(MillardCurves, TheActiveCurveRisesToOneAtTheOptimalLengthAndFallsToItsMinimum) {
  for (const double minimum : {0.0, 0.1}) {
    millard::ActiveForceLength p;
    p.minimum_value = minimum;
    const QuinticBezierCurve c = millard::active_force_length_curve(p);
    EXPECT_NEAR(c.value(1.0), 1.0, 1e-15);
    EXPECT_NEAR(c.slope(1.0), 0.0, 1e-12);
    EXPECT_EQ(c.value(p.min_norm_active_fiber_length), minimum);
    EXPECT_NEAR(c.value(p.max_norm_active_fiber_length), minimum, 1e-15);
    EXPECT_EQ(c.value(0.0), minimum);  // flat beyond its ends
    EXPECT_EQ(c.value(3.0), minimum);
    EXPECT_EQ(c.pieces().size(), 5u);
    double previous = c.value(p.min_norm_active_fiber_length);
    for (double x = p.min_norm_active_fiber_length + 0.01; x <= 1.0; x += 0.01) {
      EXPECT_GE(c.value(x), previous) << x;  // the ascending limbs rise
      previous = c.value(x);
    }
    expect_smooth(c, "active");
  }
}

TEST(MillardCurves, ThePassiveCurveReachesOneAtItsStrainWithItsStiffness) {
  millard::FiberForceLength p;
  const QuinticBezierCurve c = millard::fiber_force_length_curve(p);
  EXPECT_EQ(c.value(1.0), 0.0);
  EXPECT_EQ(c.value(0.5), 0.0);
  EXPECT_NEAR(c.value(1.7), 1.0, 1e-15);
  EXPECT_NEAR(c.slope(1.7), 2.0 / 0.7, 1e-12);  // OpenSim's default stiffness
  EXPECT_NEAR(c.value(2.0), 1.0 + 0.3 * 2.0 / 0.7, 1e-13);  // linear beyond
  EXPECT_NEAR(c.slope(1.0 + 1e-12), 0.0, 1e-9);
  expect_smooth(c, "passive");
  p.stiffness_at_low_force = 0.3;
  p.stiffness_at_one_norm_force = 4.0;
  p.curviness = 0.5;
  EXPECT_NEAR(millard::fiber_force_length_curve(p).slope(1.7), 4.0, 1e-12);
  p.curviness.reset();  // the three are set together
  EXPECT_THROW(millard::fiber_force_length_curve(p), std::invalid_argument);
}

TEST(MillardCurves, TheTendonCurveReachesOneAtItsStrainAndIsLinearPastItsToe) {
  millard::TendonForceLength p;
  p.strain_at_one_norm_force = 0.049;
  const QuinticBezierCurve c = millard::tendon_force_length_curve(p);
  const double k = 1.375 / 0.049;
  EXPECT_EQ(c.value(1.0), 0.0);
  EXPECT_EQ(c.value(0.9), 0.0);
  EXPECT_NEAR(c.value(1.049), 1.0, 1e-14);
  EXPECT_NEAR(c.slope(1.049), k, 1e-12);
  // The toe ends at 2/3 F0M, where the line through (1.049, 1) reaches it.
  EXPECT_NEAR(c.y_end(), 2.0 / 3.0, 1e-15);
  EXPECT_NEAR(c.x_end(), 1.049 + (2.0 / 3.0 - 1.0) / k, 1e-15);
  EXPECT_NEAR(c.value(1.1), 1.0 + k * (1.1 - 1.049), 1e-13);
  expect_smooth(c, "tendon");
}

TEST(MillardCurves, TheForceVelocityCurveIsOneAtRestWithItsIsometricSlope) {
  const millard::ForceVelocity p;
  const QuinticBezierCurve c = millard::force_velocity_curve(p);
  EXPECT_EQ(c.value(0.0), 1.0);
  EXPECT_NEAR(c.slope(0.0), 5.0, 1e-12);
  EXPECT_EQ(c.value(-1.0), 0.0);
  EXPECT_NEAR(c.value(1.0), 1.4, 1e-15);
  expect_smooth(c, "force-velocity");
}

TEST(MillardCurves, ParametersOpenSimRefusesAreRefused) {
  millard::ActiveForceLength a;
  a.transition_norm_fiber_length = a.min_norm_active_fiber_length;
  EXPECT_THROW(millard::active_force_length_curve(a), std::invalid_argument);
  millard::TendonForceLength t;
  t.strain_at_one_norm_force = 0.0;
  EXPECT_THROW(millard::tendon_force_length_curve(t), std::invalid_argument);
  millard::ForceVelocity v;
  v.max_eccentric_velocity_force_multiplier = 1.0;
  EXPECT_THROW(millard::force_velocity_curve(v), std::invalid_argument);
  EXPECT_THROW(make_muscle_model("Millard2012EquilibriumMuscle",
                                 {{"FiberForceLengthCurve.strain_at_one_norm_force", -1.0}}),
               std::invalid_argument);
  EXPECT_THROW(make_muscle_model("NoSuchMuscle", {}), std::invalid_argument);
}

TEST(Thelen2003Muscle, ItsCurvesHaveThelensValuesAndAreSmooth) {
  Thelen2003Parameters p;
  p.fmax_tendon_strain = 0.033;
  p.kshape_active = 0.5;
  p.kshape_passive = 4.0;
  const Thelen2003Muscle m(p);
  double s;
  EXPECT_EQ(m.active_force_length(1.0, s), 1.0);
  EXPECT_EQ(s, 0.0);
  EXPECT_NEAR(m.passive_force_length(1.6, s), 1.0, 1e-14);
  EXPECT_EQ(m.passive_force_length(1.0, s), 0.0);
  EXPECT_NEAR(m.tendon_force_length(1.033, s), 1.0, 1e-14);
  EXPECT_EQ(m.tendon_force_length(1.0, s), 0.0);
  // The toe meets the line at 0.33 F0M with one slope.
  const double toe = 1.0 + m.toe_strain(), d = 1e-10;
  double below, above;
  EXPECT_NEAR(m.tendon_force_length(toe, s), 0.33, 1e-12);
  m.tendon_force_length(toe - d, below);
  m.tendon_force_length(toe + d, above);
  EXPECT_NEAR(below, above, 1e-5 * above);
  for (double x : {0.6, 0.9, 1.2, 1.5}) {
    const double h = 1e-6;
    double s0, s1, s2;
    m.active_force_length(x, s0);
    EXPECT_NEAR(s0, (m.active_force_length(x + h, s1) - m.active_force_length(x - h, s2)) / (2 * h),
                1e-7);
  }
}

// Each model's equilibrium at random lengths: the tendon carries what the fibers
// pull along it (to OpenSim's tolerance, 1e-8 F0M), the lengths add up, and the
// fibers keep their thickness.
void expect_equilibria(const MuscleModel& model, double activation, std::uint32_t seed) {
  MuscleTendonParameters p;
  p.max_force = 1200.0;
  p.optimal_fiber_length = 0.09;
  p.tendon_slack_length = 0.25;
  p.pennation_angle = 0.3;
  p.activation = activation;
  p.model = &model;
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> length(0.2, 0.45);
  int pulling = 0;
  for (int i = 0; i < 300; ++i) {
    const double lmt = length(random);
    const MuscleTendonEquilibrium e = solve_isometric(p, lmt);
    const std::string where = std::string(model.kind()) + " at " + std::to_string(lmt);
    EXPECT_NEAR(e.tendon_length + e.fiber_length * std::cos(e.pennation_angle), lmt, 1e-14)
        << where;
    if (e.fiber_at_minimum) continue;
    ++pulling;
    EXPECT_NEAR(e.fiber_length * std::sin(e.pennation_angle),
                p.optimal_fiber_length * std::sin(p.pennation_angle), 1e-14)
        << where;
    EXPECT_NEAR(e.tendon_force,
                (e.active_fiber_force + e.passive_fiber_force) * std::cos(e.pennation_angle),
                1e-8 * p.max_force)
        << where;
  }
  EXPECT_GT(pulling, 150);  // of 300; the shortest leave the tendon slack
}

TEST(MuscleModels, TheTendonCarriesWhatTheFibersPullAtRandomLengths) {
  const auto millard = make_muscle_model("Millard2012EquilibriumMuscle", {});
  const auto rigid =
      make_muscle_model("Millard2012EquilibriumMuscle", {{"ignore_tendon_compliance", 1.0}});
  const auto thelen = make_muscle_model("Thelen2003Muscle", {});
  for (const double a : {1.0, 0.6, 0.2}) {
    expect_equilibria(*millard, a, 1);
    expect_equilibria(*rigid, a, 2);
    expect_equilibria(*thelen, a, 3);
  }
}

TEST(MuscleModels, LessActivationPullsLessAndStopsAtTheMinimumActivation) {
  for (const char* kind : {"Millard2012EquilibriumMuscle", "Thelen2003Muscle"}) {
    const auto model = make_muscle_model(kind, {});
    MuscleTendonParameters p;
    p.max_force = 1000.0;
    p.optimal_fiber_length = 0.1;
    p.tendon_slack_length = 0.2;
    p.pennation_angle = 0.1;
    p.model = model.get();
    const double lmt = 0.3;  // the fibers near their optimal length
    double previous = 1e300;
    for (const double a : {1.0, 0.75, 0.5, 0.25, 0.1}) {
      p.activation = a;
      const MuscleTendonEquilibrium e = solve_isometric(p, lmt);
      EXPECT_LT(e.tendon_force, previous) << kind << " " << a;
      previous = e.tendon_force;
      // The active force is a times the curve at the fiber length.
      p.activation = 1.0;
      const double full_active_at_lm = [&] {
        if (const auto* m = dynamic_cast<const Millard2012Muscle*>(model.get())) {
          return m->active_curve().value(e.normalized_fiber_length);
        }
        double s;
        return dynamic_cast<const Thelen2003Muscle&>(*model).active_force_length(
            e.normalized_fiber_length, s);
      }();
      EXPECT_NEAR(e.active_fiber_force, a * p.max_force * full_active_at_lm, 1e-5) << kind;
    }
    p.activation = 0.001;  // below the models' minimum activation, 0.01
    const double below = solve_isometric(p, lmt).tendon_force;
    p.activation = 0.01;
    EXPECT_EQ(below, solve_isometric(p, lmt).tendon_force) << kind;
  }
}

TEST(MuscleModels, ShortMusclesHoldTheirFibersAtTheShortestLength) {
  const auto model = make_muscle_model("Millard2012EquilibriumMuscle", {});
  const auto& millard = dynamic_cast<const Millard2012Muscle&>(*model);
  MuscleTendonParameters p;
  p.max_force = 1000.0;
  p.optimal_fiber_length = 0.1;
  p.tendon_slack_length = 0.2;
  p.pennation_angle = 0.2;
  p.model = model.get();
  const MuscleTendonEquilibrium e = solve_isometric(p, 0.19);  // the tendon is slack
  EXPECT_TRUE(e.fiber_at_minimum);
  EXPECT_EQ(e.fiber_length, millard.minimum_fiber_length(0.1, 0.2));
  EXPECT_EQ(e.fiber_length, std::max((0.47 - 0.0259) * 0.1, 0.1 * std::sin(0.2) / std::sin(std::acos(0.1))));
  EXPECT_EQ(e.tendon_force, 0.0);
  EXPECT_EQ(e.active_fiber_force, 0.0);
}

TEST(MuscleModels, PropertiesReadBackToTheSameModel) {
  const MuscleModelProperties set = {{"ignore_tendon_compliance", 1.0},
                                     {"ActiveForceLengthCurve.minimum_value", 0.0},
                                     {"TendonForceLengthCurve.strain_at_one_norm_force", 0.06},
                                     {"TendonForceLengthCurve.stiffness_at_one_norm_force", 30.0},
                                     {"TendonForceLengthCurve.norm_force_at_toe_end", 0.5},
                                     {"TendonForceLengthCurve.curviness", 0.4}};
  const auto a = make_muscle_model("Millard2012EquilibriumMuscle", set);
  const auto b = make_muscle_model("Millard2012EquilibriumMuscle", a->properties());
  EXPECT_EQ(a->properties(), b->properties());
  for (const auto& [name, value] : set) EXPECT_EQ(property_or(a->properties(), name, -1), value);
  // Optional properties left unset are not listed.
  EXPECT_FALSE(has_property(a->properties(), "FiberForceLengthCurve.curviness"));
  std::vector<std::string> ignored;
  make_muscle_model("Thelen2003Muscle", {{"Af", 0.3}, {"nonsense", 1.0}}, &ignored);
  EXPECT_EQ(ignored, std::vector<std::string>{"nonsense"});
}

TEST(MuscleModels, SampledCurvesFollowTheModelsCurves) {
  const auto model = make_muscle_model("Millard2012EquilibriumMuscle", {});
  const auto& m = dynamic_cast<const Millard2012Muscle&>(*model);
  const ScalarFunction tendon = m.sampled_curve(MuscleCurve::TendonForceLength);
  const ScalarFunction active = m.sampled_curve(MuscleCurve::ActiveForceLength);
  for (double strain = 0.0; strain < 0.08; strain += 0.001) {
    EXPECT_NEAR(tendon.value(strain), m.tendon_curve().value(1.0 + strain), 2e-3) << strain;
  }
  for (double l = 0.5; l < 1.8; l += 0.01) {
    EXPECT_NEAR(active.value(l), m.active_curve().value(l), 2e-3) << l;
  }
}

}  // namespace
}  // namespace reconsim
