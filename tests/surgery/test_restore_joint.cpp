// RestoreJoint: a joint and the kinematic functions its dofs use go back to their
// definitions as loaded; undo and redo; the rest of the model is left as edited.
#include <gtest/gtest.h>

#include <stdexcept>

#include "reconsim/model/Evaluation.h"
#include "reconsim/model/Units.h"
#include "surgery/SurgeryFixture.h"

namespace reconsim {
namespace {

using test::model_differences;
using test::shipped_model;

// The joint editor's edits of the knee: a dragged spline knot of its tx (f5) and
// its rotation (f4), an axis and a constant.
void edit_knee(SurgerySession& session) {
  const Model& m = session.model();
  const ScalarFunction& f5 = m.functions[m.find_function("f5")].curve;
  const ScalarFunction& f4 = m.functions[m.find_function("f4")].curve;
  session.apply(MoveFunctionPoint{"f5", 1, f5.x()[1], f5.y()[1] + 0.004});
  session.apply(MoveFunctionPoint{"f4", 1, f4.x()[1], f4.y()[1] + degrees_to_radians(5)});
  session.apply(SetJointAxis{"knee", 0, Eigen::Vector3d(1, 0.2, 0)});
  session.apply(SetJointConstant{"knee", kTz, 0, 0.003});
}

double muscle_length_at_knee(const Model& model, const char* muscle, double knee_degrees) {
  State state(model);
  state.q[model.find_coordinate("knee_angle")] = degrees_to_radians(knee_degrees);
  evaluate_pose(model, state);
  return state.muscles[model.find_muscle(muscle)].muscle_tendon_length;
}

TEST(RestoreJoint, GivesBackTheLoadedJointAndItsFunctions) {
  SurgerySession session(shipped_model());
  edit_knee(session);
  ASSERT_FALSE(model_differences(session.model(), shipped_model()).empty());
  const double edited = muscle_length_at_knee(session.model(), "RF", -60);
  EXPECT_NE(edited, muscle_length_at_knee(shipped_model(), "RF", -60));

  session.apply(RestoreJoint{"knee"});
  EXPECT_EQ(model_differences(session.model(), shipped_model()), std::vector<std::string>{});
  EXPECT_EQ(muscle_length_at_knee(session.model(), "RF", -60),
            muscle_length_at_knee(shipped_model(), "RF", -60));
  EXPECT_EQ(to_lua(session.model(), RestoreJoint{"knee"}), "m:restore_joint(\"knee\")");
  const std::string text = session.procedure();
  EXPECT_NE(text.find("\nm:restore_joint(\"knee\")\n"), std::string::npos) << text;
  EXPECT_EQ(session.operations().size(), 5u);  // restoring is itself an operation
}

TEST(RestoreJoint, UndoGivesBackTheEditedJointAndRedoTheLoadedOne) {
  SurgerySession session(shipped_model());
  edit_knee(session);
  const Model edited = session.model();
  session.apply(RestoreJoint{"knee"});
  session.undo();
  EXPECT_EQ(model_differences(session.model(), edited), std::vector<std::string>{});
  session.redo();
  EXPECT_EQ(model_differences(session.model(), shipped_model()), std::vector<std::string>{});
  while (session.can_undo()) session.undo();
  EXPECT_EQ(model_differences(session.model(), shipped_model()), std::vector<std::string>{});

  // Replaying the procedure's operations gives the same model again.
  SurgerySession replay(shipped_model());
  session.redo();
  for (const Operation& op : session.operations()) replay.apply(op);
  EXPECT_EQ(model_differences(replay.model(), session.model()), std::vector<std::string>{});
}

TEST(RestoreJoint, LeavesOtherJointsFunctionsAndMusclesAsEdited) {
  SurgerySession expected(shipped_model());
  expected.apply(SetJointAxis{"ankle", 2, Eigen::Vector3d(0, 0.1, 1)});
  const ScalarFunction& f7 = expected.model().functions[expected.model().find_function("f7")].curve;
  expected.apply(MoveFunctionPoint{"f7", 0, f7.x()[0], f7.y()[0] + 0.001});  // the patella's
  expected.apply(ChangeTendonLength{"SOL", 0.01});

  SurgerySession session(shipped_model());
  for (const Operation& op : expected.operations()) session.apply(op);
  edit_knee(session);
  session.apply(RestoreJoint{"knee"});
  EXPECT_EQ(model_differences(session.model(), expected.model()), std::vector<std::string>{});
}

TEST(RestoreJoint, ReplacesTheKinematicsAsAWhole) {
  SurgerySession session(shipped_model());
  const ModelPart part = part_changed_by(session.model(), RestoreJoint{"knee"});
  EXPECT_EQ(part.kind, ModelPart::Kind::Kinematics);
  EXPECT_EQ(part.index, session.model().find_joint("knee"));
  // Restoring an unedited joint is allowed and changes nothing.
  session.apply(RestoreJoint{"hip"});
  EXPECT_EQ(model_differences(session.model(), shipped_model()), std::vector<std::string>{});
}

TEST(RestoreJoint, UnknownJointsAreRejected) {
  SurgerySession session(shipped_model());
  try {
    session.apply(RestoreJoint{"elbow"});
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown joint 'elbow'");
  }
  EXPECT_FALSE(session.can_undo());

  // A joint the original model does not have: checked against the original too.
  Model original = shipped_model();
  original.joints[original.find_joint("knee")].name = "old_knee";
  EXPECT_THROW(validate(shipped_model(), original, RestoreJoint{"knee"}), std::invalid_argument);
  try {
    validate(shipped_model(), original, RestoreJoint{"knee"});
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "joint knee is not in the original model");
  }
}

}  // namespace
}  // namespace reconsim
