// The osteotomy's option to keep normalized fiber lengths: with
// keep_fiber_lengths, every muscle whose path the cut changes gets the tendon slack
// length that gives it, at the model's default pose and full activation, the same
// equilibrium fiber length (and so force) as before; the others are untouched.
// Without it, the fiber lengths change.
#include <gtest/gtest.h>

#include <cmath>

#include "reconsim/model/Kinematics.h"
#include "reconsim/model/ModelCompare.h"
#include "reconsim/model/MusclePath.h"
#include "reconsim/model/MuscleTendon.h"
#include "surgery/SurgeryFixture.h"
#include "reconsim/surgery/SurgerySession.h"

namespace reconsim {
namespace {

// A femoral cut 0.3 m down the shaft, the distal femur moved 15 mm down the shaft
// and turned 10 degrees: the muscles crossing the cut lengthen or shorten.
Osteotomy lengthening_cut() {
  Osteotomy o;
  o.segment = "femur";
  o.point = {0.0, -0.3, 0.0};
  o.normal = {0.0, 1.0, 0.0};
  o.translation = {0.0, -0.015, 0.0};
  o.axis = {0.0, 1.0, 0.0};
  o.angle = 10.0 * 3.14159265358979323846 / 180.0;
  o.pivot = o.point;
  return o;
}

struct AtDefaultPose {
  double muscle_tendon_length, fiber_length, force;
};

AtDefaultPose at_default_pose(const Model& model, int m) {
  State state(model);
  update_kinematics(model, state);
  MuscleTendonParameters p = MuscleTendonParameters::of(model, m);
  p.activation = 1.0;
  const double lmt = muscle_tendon_length(model, m, state);
  const MuscleTendonEquilibrium e = solve_isometric(p, lmt);
  return {lmt, e.fiber_length, e.tendon_force};
}

TEST(OsteotomyFiberLengths, KeptWhenAskedByTheTendonSlackLength) {
  const Model& model = test::shipped_model();
  Osteotomy o = lengthening_cut();
  o.keep_fiber_lengths = true;
  SurgerySession session(model);
  session.apply(o);
  const Model& cut = session.model();
  int changed = 0;
  for (int m = 0; m < static_cast<int>(model.muscles.size()); ++m) {
    const AtDefaultPose pre = at_default_pose(model, m);
    const AtDefaultPose post = at_default_pose(cut, m);
    const std::string& name = model.muscles[m].name;
    const double slack_before = model.parameter(m, MuscleParameter::TendonSlackLength);
    const double slack_after = cut.parameter(m, MuscleParameter::TendonSlackLength);
    if (pre.muscle_tendon_length == post.muscle_tendon_length) {
      EXPECT_EQ(slack_after, slack_before) << name;
      continue;
    }
    ++changed;
    EXPECT_NE(slack_after, slack_before) << name;
    EXPECT_NEAR(post.fiber_length, pre.fiber_length, 1e-9) << name;
    EXPECT_NEAR(post.force, pre.force, 1e-6 * model.parameter(m, MuscleParameter::MaxForce))
        << name;
  }
  // The vasti, the short head of biceps, gastrocnemii... cross the cut.
  EXPECT_GE(changed, 5);
  EXPECT_NE(session.procedure().find("keep_fiber_lengths = true"), std::string::npos);
  session.undo();
  EXPECT_EQ(compare_models(session.model(), model), std::vector<std::string>{});
}

TEST(OsteotomyFiberLengths, ChangeWithoutTheOption) {
  const Model& model = test::shipped_model();
  SurgerySession session(model);
  session.apply(lengthening_cut());
  int moved = 0;
  for (int m = 0; m < static_cast<int>(model.muscles.size()); ++m) {
    EXPECT_EQ(session.model().parameter(m, MuscleParameter::TendonSlackLength),
              model.parameter(m, MuscleParameter::TendonSlackLength));
    if (std::abs(at_default_pose(session.model(), m).fiber_length -
                 at_default_pose(model, m).fiber_length) > 1e-4) {
      ++moved;
    }
  }
  EXPECT_GE(moved, 5);
}

}  // namespace
}  // namespace reconsim
