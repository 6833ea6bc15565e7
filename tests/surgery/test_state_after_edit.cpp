// The one rule by which a State follows an edit (SurgerySession::apply(op, state),
// undo(state), redo(state)), which a script's model and a host's document both use:
// after an edit that changes the topology the State is planned again; after one
// that does not, its plan is kept; either way, evaluated, it gives exactly what a
// State made afresh for the edited model at the same pose gives. The pose is kept,
// except a coordinate the edit set or whose recorded value it changed.
#include <gtest/gtest.h>

#include <cmath>

#include "surgery/SurgeryFixture.h"
#include "reconsim/model/Evaluation.h"
#include "reconsim/model/Units.h"

namespace reconsim {
namespace {

using test::shipped_model;

Osteotomy femoral_cut() {
  Osteotomy o;
  o.segment = "femur";
  o.point = {0.0, -0.3, 0.0};
  o.normal = {0.0, 1.0, 0.0};
  o.axis = {0.0, 1.0, 0.0};
  o.angle = degrees_to_radians(20.0);
  o.pivot = o.point;
  return o;
}

// A pose away from the model's recorded one, as a slider drag leaves it.
void move_pose(const Model& model, State& state) {
  state.q[model.find_coordinate("knee_angle")] = degrees_to_radians(-40.0);
  state.q[model.find_coordinate("ankle_angle")] = degrees_to_radians(10.0);
}

// `state` evaluated against a State made afresh for `model` at the same pose:
// the walk, every segment's place, and every muscle's length, force and moment arms.
void expect_as_fresh(const Model& model, State& state) {
  evaluate_pose(model, state);
  State fresh(model);
  fresh.q = state.q;
  evaluate_pose(model, fresh);
  ASSERT_EQ(state.walk.size(), fresh.walk.size());
  for (std::size_t k = 0; k < fresh.walk.size(); ++k) {
    EXPECT_EQ(state.walk[k].joint, fresh.walk[k].joint) << "step " << k;
    EXPECT_EQ(state.walk[k].to_segment, fresh.walk[k].to_segment) << "step " << k;
  }
  ASSERT_EQ(state.segment_to_root.size(), model.segments.size());
  for (std::size_t s = 0; s < model.segments.size(); ++s) {
    EXPECT_EQ(state.segment_to_root[s].translation, fresh.segment_to_root[s].translation)
        << model.segments[s].name;
  }
  ASSERT_EQ(state.muscles.size(), model.muscles.size());
  for (std::size_t m = 0; m < model.muscles.size(); ++m) {
    EXPECT_EQ(state.muscles[m].muscle_tendon_length, fresh.muscles[m].muscle_tendon_length)
        << model.muscles[m].name;
    EXPECT_EQ(state.muscles[m].tendon_force, fresh.muscles[m].tendon_force)
        << model.muscles[m].name;
  }
  EXPECT_EQ(state.moment_arms, fresh.moment_arms);
}

TEST(StateAfterEdit, AnOsteotomyAndItsUndoReplanTheState) {
  SurgerySession session(shipped_model());
  State state(session.model());
  move_pose(session.model(), state);
  evaluate_pose(session.model(), state);
  const std::vector<double> pose = state.q;
  const std::size_t steps = state.walk.size();

  session.apply(femoral_cut(), state);
  // A new segment on a new joint: the walk has a step more, and reaches the fragment.
  EXPECT_EQ(state.walk.size(), steps + 1);
  const int fragment = session.model().find_segment("femur_distal");
  bool reached = false;
  for (const KinematicStep& step : state.walk) reached = reached || step.to_segment == fragment;
  EXPECT_TRUE(reached);
  EXPECT_EQ(state.q, pose);
  expect_as_fresh(session.model(), state);

  session.undo(state);
  EXPECT_EQ(state.walk.size(), steps);
  EXPECT_EQ(state.q, pose);
  expect_as_fresh(session.model(), state);

  session.redo(state);
  EXPECT_EQ(state.walk.size(), steps + 1);
  expect_as_fresh(session.model(), state);
}

TEST(StateAfterEdit, AnEditThatKeepsTheTopologyKeepsThePlanAndThePose) {
  SurgerySession session(shipped_model());
  State state(session.model());
  move_pose(session.model(), state);
  evaluate_pose(session.model(), state);
  const std::vector<double> pose = state.q;
  const std::vector<KinematicStep> walk = state.walk;
  const int sol = session.model().find_muscle("SOL");
  const double force_before = state.muscles[sol].tendon_force;

  session.apply(ChangeTendonLength{"SOL", 0.01}, state);
  EXPECT_EQ(state.walk.size(), walk.size());
  EXPECT_EQ(state.q, pose);
  expect_as_fresh(session.model(), state);
  // The evaluation is of the edited model: a longer tendon, less force here.
  EXPECT_LT(state.muscles[sol].tendon_force, force_before);

  session.undo(state);
  EXPECT_EQ(state.q, pose);
  expect_as_fresh(session.model(), state);
  EXPECT_EQ(state.muscles[sol].tendon_force, force_before);
}

TEST(StateAfterEdit, RemovingAMuscleSizesTheEvaluationForTheMusclesLeft) {
  SurgerySession session(shipped_model());
  State state(session.model());
  evaluate_pose(session.model(), state);
  session.apply(RemoveMuscle{"GRA"}, state);
  expect_as_fresh(session.model(), state);
  EXPECT_EQ(state.muscles.size(), shipped_model().muscles.size() - 1);
  session.undo(state);
  expect_as_fresh(session.model(), state);
  EXPECT_EQ(state.muscles.size(), shipped_model().muscles.size());
}

TEST(StateAfterEdit, ThePoseFollowsACoordinateTheEditSetAndItsUndo) {
  SurgerySession session(shipped_model());
  State state(session.model());
  const int knee = session.model().find_coordinate("knee_angle");
  const int ankle = session.model().find_coordinate("ankle_angle");
  const double recorded = session.model().coordinates[knee].default_value;
  move_pose(session.model(), state);
  const double dragged_ankle = state.q[ankle];

  session.apply(SetCoordinate{"knee_angle", degrees_to_radians(-30.0)}, state);
  EXPECT_EQ(state.q[knee], degrees_to_radians(-30.0));
  EXPECT_EQ(state.q[ankle], dragged_ankle);  // not set by the edit: kept
  session.undo(state);
  EXPECT_EQ(state.q[knee], recorded);  // the recorded pose undoes with its edit
  session.redo(state);
  EXPECT_EQ(state.q[knee], degrees_to_radians(-30.0));

  // Recording the value the model already holds still poses the model there.
  state.q[knee] = degrees_to_radians(-60.0);
  session.apply(SetCoordinate{"knee_angle", degrees_to_radians(-30.0)}, state);
  EXPECT_EQ(state.q[knee], degrees_to_radians(-30.0));

  // Any other edit leaves a dragged pose where it is.
  state.q[knee] = degrees_to_radians(-60.0);
  session.apply(ChangeTendonLength{"SOL", 0.01}, state);
  EXPECT_EQ(state.q[knee], degrees_to_radians(-60.0));
}

TEST(StateAfterEdit, AFailedEditChangesNeitherTheModelNorTheState) {
  SurgerySession session(shipped_model());
  State state(session.model());
  move_pose(session.model(), state);
  const std::vector<double> pose = state.q;
  EXPECT_THROW(session.apply(ChangeTendonLength{"NOSUCH", 0.01}, state), std::invalid_argument);
  EXPECT_THROW(session.apply(SetCoordinate{"knee_angle", 1.0}, state), std::invalid_argument);
  EXPECT_EQ(state.q, pose);
  EXPECT_FALSE(session.can_undo());
  EXPECT_TRUE(test::model_differences(session.model(), shipped_model()).empty());
}

}  // namespace
}  // namespace reconsim
