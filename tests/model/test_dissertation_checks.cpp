// The checks of Chapters 3 and 4 of the dissertation that this copy keeps, run on
// the shipped model: full activation, active + passive forces; a group's moment
// counts the members of the muscle file's group whose moment has the group's
// direction; knee angles are negative in flexion, ankle angles positive in
// dorsiflexion.
#include <gtest/gtest.h>

#include "common/ShippedModel.h"
#include "reconsim/model/Sweep.h"

namespace reconsim {
namespace {

using test::coordinate;
using test::group;
using test::lower_limb;
using test::muscle;

struct GroupCurve {
  std::vector<double> angle_deg;
  std::vector<double> moment;  // in the group's direction, positive
};

// The moment of `group_name` in its named direction over `swept` (degrees), the
// other coordinates at `fixed` (degrees).
GroupCurve group_moment_curve(const char* group_name, const char* swept, double from_deg,
                              double to_deg,
                              std::vector<std::pair<const char*, double>> fixed = {},
                              Quantity quantity = Quantity::Moment) {
  const Model& model = lower_limb();
  int moment_coordinate = -1, sign = 0;
  EXPECT_TRUE(group_direction(model, group_name, moment_coordinate, sign)) << group_name;
  State pose(model);
  for (const auto& [name, value] : fixed) pose.q[coordinate(name)] = degrees_to_radians(value);
  SweepRequest request;
  request.coordinate = coordinate(swept);
  request.from = degrees_to_radians(from_deg);
  request.to = degrees_to_radians(to_deg);
  request.step = degrees_to_radians(0.5);
  request.quantity = quantity;
  request.muscles = group(group_name);
  request.moment_coordinate = moment_coordinate;
  request.sum = true;
  request.direction = sign;
  const SweepResult result = sweep(model, pose, request);
  GroupCurve curve;
  for (std::size_t i = 0; i < result.x.size(); ++i) {
    curve.angle_deg.push_back(radians_to_degrees(result.x[i]));
    curve.moment.push_back(sign * result.curves[0][i]);
  }
  return curve;
}

Peak peak(const GroupCurve& c) { return peak_of(c.angle_deg, c.moment); }

double value_at(const GroupCurve& c, double angle_deg) {
  for (std::size_t i = 0; i < c.angle_deg.size(); ++i) {
    if (std::abs(c.angle_deg[i] - angle_deg) < 1e-9) return c.moment[i];
  }
  ADD_FAILURE() << "no sample at " << angle_deg;
  return 0;
}

// Section 4.5.2: "The peak moment calculated with the model (215 Nm) ... The
// computed moment peaks near 30 degrees of knee flexion" (hip extended, Fig. 4.11).
TEST(Dissertation, KneeExtensionMomentWithTheHipExtendedPeaksAt215NmNear30Degrees) {
  const Peak p = peak(group_moment_curve("knee_ext", "knee_angle", -90, 0));
  EXPECT_NEAR(p.value, 215, 15);
  EXPECT_NEAR(-p.x, 30, 8);
}

// Figure 4.4 and section 4.5.2: "the moment arm peaks near 30 degrees and decreases
// with knee flexion"; the rectus femoris knee extension moment arm peaks between 15
// and 35 degrees of flexion.
TEST(Dissertation, RectusFemorisKneeMomentArmPeaksBetween15And35DegreesOfFlexion) {
  const Model& model = lower_limb();
  State pose(model);
  SweepRequest request;
  request.coordinate = coordinate("knee_angle");
  request.from = degrees_to_radians(-90);
  request.to = 0;
  request.step = degrees_to_radians(0.5);
  request.quantity = Quantity::MomentArm;
  request.muscles = {muscle("RF")};
  const SweepResult r = sweep(model, pose, request);
  const Peak p = peak_of(r.x, r.curves[0]);
  EXPECT_GT(p.value, 0) << "an extension moment arm is positive (knee extension is positive)";
  EXPECT_GE(-radians_to_degrees(p.x), 15);
  EXPECT_LE(-radians_to_degrees(p.x), 35);
}

// Section 4.5.1: "The peak moment calculated with the model (42 Nm) is similar to
// the peak moment measured by Marsh et al. (45 Nm)" (dorsiflexion, Fig. 4.10).
TEST(Dissertation, PeakDorsiflexionMomentIs42Nm) {
  const Peak p = peak(group_moment_curve("ankle_df", "ankle_angle", -40, 33));
  EXPECT_NEAR(p.value, 42, 4);
}

// Section 4.5.1: "Soleus and gastrocnemius, together, provide about 85% of the total
// plantarflexion moment at the ankle angle where the moment peaks" (knee extended),
// and "the peak moment is greater with the knee extended" than flexed 90 degrees.
TEST(Dissertation, SoleusAndGastrocnemiusGive85PercentOfThePeakPlantarflexionMoment) {
  const GroupCurve extended = group_moment_curve("ankle_pf", "ankle_angle", -40, 33);
  const Peak p = peak(extended);
  const Model& model = lower_limb();
  State pose(model);
  pose.q[coordinate("ankle_angle")] = degrees_to_radians(p.x);
  evaluate_pose(model, pose);
  const int ankle = coordinate("ankle_angle");
  const double triceps = -total_moment(pose, {muscle("SOL"), muscle("MEDGAS"), muscle("LATGAS")},
                                       ankle, ForcePart::ActivePlusPassive, -1);
  EXPECT_NEAR(triceps / p.value, 0.85, 0.05);
  const Peak flexed =
      peak(group_moment_curve("ankle_pf", "ankle_angle", -40, 33, {{"knee_angle", -90}}));
  EXPECT_GT(p.value, flexed.value);
}

// Section 4.5.3: "The maximum computed and experimental moments are about 170 Nm"
// (hip extension with the knee flexed 90 degrees, Fig. 4.15) and "at the anatomical
// position, computed moment is greater with the knee extended (100 Nm) than flexed
// (50Nm)".
TEST(Dissertation, HipExtensionMomentWithTheKneeFlexed90) {
  const GroupCurve flexed =
      group_moment_curve("hip_ext", "hip_flexion", -10, 120, {{"knee_angle", -90}});
  EXPECT_NEAR(peak(flexed).value, 170, 20);
  EXPECT_NEAR(value_at(flexed, 0), 50, 8);
}

// The one statement known not to follow from the appendix data: "at the anatomical
// position, computed moment is greater with the knee extended (100 Nm)". The
// appendix model gives more; this records what it gives, so a change shows.
TEST(Dissertation, HipExtensionMomentAtTheAnatomicalPositionWithTheKneeExtended) {
  const GroupCurve extended = group_moment_curve("hip_ext", "hip_flexion", -10, 120);
  const GroupCurve flexed =
      group_moment_curve("hip_ext", "hip_flexion", -10, 120, {{"knee_angle", -90}});
  EXPECT_NEAR(value_at(extended, 0), 129.4, 0.5);  // the text says about 100
  EXPECT_GT(value_at(extended, 0), value_at(flexed, 0));  // as the text says
}

// Section 4.5.2: "The computed and experimental moments both peak at about 15
// degrees of knee flexion" (knee flexion with the hip extended, Fig. 4.13).
TEST(Dissertation, KneeFlexionMomentWithTheHipExtendedPeaksNear15Degrees) {
  const Peak p = peak(group_moment_curve("knee_bend", "knee_angle", -90, 0));
  EXPECT_NEAR(-p.x, 15, 5);
}

// Figure 3.6: "Note that the angle of peak soleus force changes by 15 degrees for a
// 1cm change in lsT" (soleus active force versus ankle angle).
TEST(Dissertation, ShorteningTheSoleusTendon1cmMovesItsAngleOfPeakForceBy15Degrees) {
  auto angle_of_peak_active_force = [](const Model& model) {
    State pose(model);
    SweepRequest request;
    request.coordinate = model.find_coordinate("ankle_angle");
    request.from = degrees_to_radians(-40);
    request.to = degrees_to_radians(33);
    request.step = degrees_to_radians(0.25);
    request.quantity = Quantity::ActiveForce;
    request.muscles = {model.find_muscle("SOL")};
    const SweepResult r = sweep(model, pose, request);
    return radians_to_degrees(peak_of(r.x, r.curves[0]).x);
  };
  Model shortened = lower_limb();
  auto& slack = shortened.muscles[muscle("SOL")].parameter(MuscleParameter::TendonSlackLength);
  *slack -= 0.01;
  const double shift = angle_of_peak_active_force(lower_limb()) -
                       angle_of_peak_active_force(shortened);
  EXPECT_NEAR(shift, 15, 5);
}

}  // namespace
}  // namespace reconsim
