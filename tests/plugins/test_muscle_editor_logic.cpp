// The muscle editor's logic on the shipped 1990 model, without a window: the texts
// the editor shows, the operations its edits become (checked by applying them), and
// edits that are refused with a message.
#include <gtest/gtest.h>

#include <cmath>

#include "common/TestPaths.h"
#include "muscle_editor/MuscleEditorLogic.h"
#include "reconsim/io/ModelReader.h"
#include "reconsim/model/Evaluation.h"
#include "reconsim/model/MusclePath.h"
#include "reconsim/model/Units.h"

using namespace reconsim;
using namespace reconsim::muscle_editor;

namespace {

const Model& shippedModel() {
  static const Model model = load_model(test::shipped_model_dir()).model;
  return model;
}

MuscleEditorLogic muscle(const char* name) {
  const int m = shippedModel().find_muscle(name);
  EXPECT_GE(m, 0) << name;
  return MuscleEditorLogic(shippedModel(), m);
}

Model applied(const Operation& op) {
  Model model = shippedModel();
  apply_operation(model, shippedModel(), op);
  return model;
}

const Muscle& muscleOf(const Model& model, const char* name) {
  return model.muscles[model.find_muscle(name)];
}

int coordinate(const char* name) {
  return shippedModel().find_coordinate(name);
}

int parameterIndex(MuscleParameter parameter) {
  for (int i = 0; i < MuscleEditorLogic::kParameterCount; ++i) {
    if (MuscleEditorLogic::parameterFields()[i].parameter == parameter) return i;
  }
  return -1;
}

}  // namespace

TEST(MuscleEditorLogic, ShowsRectusFemorisAsTheMuscleFileHasIt) {
  const MuscleEditorLogic rf = muscle("RF");
  ASSERT_EQ(rf.pointCount(), 3);
  const std::array<QString, 5> origin = rf.pointRow(0);
  EXPECT_EQ(origin[0], QStringLiteral("pelvis"));
  EXPECT_EQ(origin[1], QStringLiteral("-29.50"));  // mm, two decimals
  EXPECT_EQ(origin[2], QStringLiteral("-31.10"));
  EXPECT_EQ(origin[3], QStringLiteral("96.80"));
  EXPECT_TRUE(origin[4].isEmpty());
  // The via point on the femur counts only over part of knee_angle (degrees).
  const std::array<QString, 5> via = rf.pointRow(1);
  EXPECT_EQ(via[0], QStringLiteral("femur"));
  EXPECT_TRUE(via[4].startsWith(QStringLiteral("knee_angle -171.88733")));
  EXPECT_EQ(rf.rangeTexts(1, coordinate("knee_angle"))[0].left(10), QStringLiteral("-171.88733"));
  EXPECT_TRUE(rf.rangeTexts(1, coordinate("hip_flexion"))[0].isEmpty());
  EXPECT_EQ(rf.positionText(2, 1), QStringLiteral("43.7"));

  EXPECT_EQ(rf.parameterText(parameterIndex(MuscleParameter::MaxForce)), QStringLiteral("779"));
  EXPECT_EQ(rf.parameterText(parameterIndex(MuscleParameter::OptimalFiberLength)),
            QStringLiteral("84"));  // mm
  EXPECT_EQ(rf.parameterText(parameterIndex(MuscleParameter::PennationAngle)),
            QStringLiteral("5"));  // degrees
}

TEST(MuscleEditorLogic, ParameterFieldsNameTheLuaFields) {
  EXPECT_EQ(MuscleEditorLogic::parameterLabel(0), QStringLiteral("Peak force (N)"));
  EXPECT_EQ(MuscleEditorLogic::parameterToolTip(0), QStringLiteral("Lua: muscle.max_force (N)"));
  EXPECT_EQ(MuscleEditorLogic::parameterToolTip(parameterIndex(MuscleParameter::TendonSlackLength)),
            QStringLiteral("Lua: muscle.tendon_slack_length (m; shown here in mm)"));
  EXPECT_EQ(MuscleEditorLogic::parameterToolTip(parameterIndex(MuscleParameter::PennationAngle)),
            QStringLiteral("Lua: muscle.pennation_angle (deg)"));
}

TEST(MuscleEditorLogic, TypedPositionMovesByMillimetresAndKeepsUntouchedFields) {
  const MuscleEditorLogic sol = muscle("SOL");
  const Eigen::Vector3d before = sol.muscle().points[0].position;
  QString error;
  // x typed, y and z left as shown.
  const std::optional<Operation> edit = sol.positionEdit(
      0, {QStringLiteral("10"), sol.positionText(0, 1), sol.positionText(0, 2)}, &error);
  ASSERT_TRUE(edit.has_value());
  EXPECT_TRUE(error.isEmpty());
  const Eigen::Vector3d after = muscleOf(applied(*edit), "SOL").points[0].position;
  EXPECT_DOUBLE_EQ(after.x(), 0.010);
  EXPECT_EQ(after.y(), before.y());  // exactly: the shown text is not read back
  EXPECT_EQ(after.z(), before.z());
}

TEST(MuscleEditorLogic, PositionAsShownIsNoEditAndTextIsRefused) {
  const MuscleEditorLogic sol = muscle("SOL");
  QString error;
  EXPECT_FALSE(sol.positionEdit(
      1, {sol.positionText(1, 0), sol.positionText(1, 1), sol.positionText(1, 2)}, &error));
  EXPECT_TRUE(error.isEmpty());
  EXPECT_FALSE(sol.positionEdit(1, {QStringLiteral("1"), QStringLiteral("two"), QStringLiteral("3")},
                                &error));
  EXPECT_EQ(error, QStringLiteral("y: \"two\" is not a number"));
}

TEST(MuscleEditorLogic, StepsMoveEverySelectedPointAlongItsAxis) {
  const MuscleEditorLogic rf = muscle("RF");
  QString error;
  const std::vector<Operation> moves = rf.stepMoves({0, 2}, 2, -1, 2.5, &error);
  ASSERT_EQ(moves.size(), 2u);
  Model model = shippedModel();
  for (const Operation& move : moves) apply_operation(model, shippedModel(), move);
  const Muscle& before = muscleOf(shippedModel(), "RF");
  const Muscle& after = muscleOf(model, "RF");
  EXPECT_DOUBLE_EQ(after.points[0].position.z(), before.points[0].position.z() - 0.0025);
  EXPECT_DOUBLE_EQ(after.points[2].position.z(), before.points[2].position.z() - 0.0025);
  EXPECT_EQ(after.points[1].position, before.points[1].position);
  EXPECT_EQ(after.points[0].position.x(), before.points[0].position.x());

  EXPECT_TRUE(rf.stepMoves({}, 0, +1, 1.0, &error).empty());
  EXPECT_EQ(error, QStringLiteral("Select a point to move"));
}

TEST(MuscleEditorLogic, NewPointLiesHalfwayAtThePose) {
  const Model& model = shippedModel();
  State state(model);
  state.q[coordinate("knee_angle")] = degrees_to_radians(-60.0);
  evaluate_pose(model, state);
  const MuscleEditorLogic sol = muscle("SOL");
  const std::optional<PointAddition> added = sol.pointAddition(0, state);
  ASSERT_TRUE(added.has_value());
  EXPECT_EQ(added->index, 1);
  const auto& add = std::get<AddPathPoint>(added->operation);
  EXPECT_EQ(add.segment, "tibia");  // the current point's segment
  Model edited = applied(added->operation);
  ASSERT_EQ(muscleOf(edited, "SOL").points.size(), 3u);
  State after(edited);
  after.q = state.q;
  evaluate_pose(edited, after);
  const auto& points = muscleOf(edited, "SOL").points;
  const Eigen::Vector3d middle =
      0.5 * (point_in_root(edited, points[0], after) + point_in_root(edited, points[2], after));
  EXPECT_LT((point_in_root(edited, points[1], after) - middle).norm(), 1e-12);

  // From the last point: between it and the one before, still at index 1.
  EXPECT_EQ(sol.pointAddition(1, state)->index, 1);
  EXPECT_EQ(std::get<AddPathPoint>(sol.pointAddition(1, state)->operation).segment, "calcn");
}

TEST(MuscleEditorLogic, PointEditsNeedAPoint) {
  const MuscleEditorLogic sol = muscle("SOL");
  QString error;
  EXPECT_FALSE(sol.pointDeletion(-1, &error));
  EXPECT_EQ(error, QStringLiteral("Select a point to delete"));
  EXPECT_FALSE(sol.boneAttachment(-1, test::shipped_model_dir(), &error));
  EXPECT_EQ(error, QStringLiteral("Select a point to attach"));
  EXPECT_FALSE(sol.rangeEdit(0, -1, QStringLiteral("0"), QStringLiteral("1"), &error));
  EXPECT_EQ(error, QStringLiteral("Select a point and a coordinate"));
  EXPECT_FALSE(sol.rangeClear(-1, 0, &error));
  EXPECT_EQ(error, QStringLiteral("Select a point and a coordinate"));

  const std::optional<Operation> deletion = muscle("RF").pointDeletion(1, &error);
  ASSERT_TRUE(deletion.has_value());
  EXPECT_EQ(muscleOf(applied(*deletion), "RF").points.size(), 2u);
}

TEST(MuscleEditorLogic, SegmentChangeIsATransfer) {
  const MuscleEditorLogic sol = muscle("SOL");
  const int calcn = shippedModel().find_segment("calcn");
  EXPECT_FALSE(sol.segmentChange(1, calcn).has_value());  // already there
  const int talus = shippedModel().find_segment("talus");
  const std::optional<Operation> change = sol.segmentChange(1, talus);
  ASSERT_TRUE(change.has_value());
  EXPECT_EQ(muscleOf(applied(*change), "SOL").points[1].segment, talus);
}

TEST(MuscleEditorLogic, RangeIsTypedInDegrees) {
  // Rectus femoris's via point on the femur (point 2 in Lua).
  const MuscleEditorLogic rf = muscle("RF");
  QString error;
  const std::optional<Operation> range = rf.rangeEdit(
      1, coordinate("knee_angle"), QStringLiteral("-90"), QStringLiteral("-10"), &error);
  ASSERT_TRUE(range.has_value());
  const auto& set = std::get<SetPointRange>(*range);
  EXPECT_EQ(set.coordinate, "knee_angle");
  EXPECT_DOUBLE_EQ(set.min, degrees_to_radians(-90.0));
  EXPECT_DOUBLE_EQ(set.max, degrees_to_radians(-10.0));
  Model edited = applied(*range);
  const MuscleEditorLogic shown(edited, edited.find_muscle("RF"));
  EXPECT_EQ(shown.rangeTexts(1, coordinate("knee_angle"))[0], QStringLiteral("-90"));
  EXPECT_EQ(shown.rangeTexts(1, coordinate("knee_angle"))[1], QStringLiteral("-10"));
  apply_operation(edited, shippedModel(), *shown.rangeClear(1, coordinate("knee_angle"), &error));
  EXPECT_TRUE(muscleOf(edited, "RF").points[1].ranges.empty());

  EXPECT_FALSE(rf.rangeEdit(1, coordinate("knee_angle"), QStringLiteral("-90"), QString(), &error));
  EXPECT_EQ(error, QStringLiteral("The range needs two numbers (min and max)"));
  // An end of the path cannot have a range: the model refuses the operation.
  const std::optional<Operation> end = muscle("SOL").rangeEdit(
      1, coordinate("knee_angle"), QStringLiteral("-90"), QStringLiteral("-10"), &error);
  ASSERT_TRUE(end.has_value());
  EXPECT_THROW(validate(shippedModel(), shippedModel(), *end), std::invalid_argument);
}

TEST(MuscleEditorLogic, ParametersAreTypedInDisplayUnits) {
  const MuscleEditorLogic sol = muscle("SOL");
  QString error;
  const int slack = parameterIndex(MuscleParameter::TendonSlackLength);
  const std::optional<Operation> edit = sol.parameterEdit(slack, QStringLiteral("278"), &error);
  ASSERT_TRUE(edit.has_value());
  EXPECT_DOUBLE_EQ(std::get<SetMuscleParameter>(*edit).value, 0.278);  // metres
  const Model edited = applied(*edit);
  EXPECT_DOUBLE_EQ(edited.parameter(edited.find_muscle("SOL"), MuscleParameter::TendonSlackLength),
                   0.278);

  const int pennation = parameterIndex(MuscleParameter::PennationAngle);
  EXPECT_DOUBLE_EQ(
      std::get<SetMuscleParameter>(*sol.parameterEdit(pennation, QStringLiteral("30"), &error)).value,
      degrees_to_radians(30.0));

  EXPECT_FALSE(sol.parameterEdit(slack, QStringLiteral("268"), &error));  // as shown
  EXPECT_TRUE(error.isEmpty());
  EXPECT_FALSE(sol.parameterEdit(slack, QStringLiteral("long"), &error));
  EXPECT_EQ(error, QStringLiteral("Tendon slack length (mm): \"long\" is not a number"));
  // A number the model refuses: the operation carries it, validation says why.
  const std::optional<Operation> negative =
      sol.parameterEdit(parameterIndex(MuscleParameter::MaxForce), QStringLiteral("-5"), &error);
  ASSERT_TRUE(negative.has_value());
  EXPECT_THROW(validate(shippedModel(), shippedModel(), *negative), std::invalid_argument);
}

TEST(MuscleEditorLogic, AttachPutsThePointOnItsBone) {
  const MuscleEditorLogic sol = muscle("SOL");
  QString error;
  const std::optional<Operation> attach = sol.boneAttachment(0, test::shipped_model_dir(), &error);
  ASSERT_TRUE(attach.has_value()) << error.toStdString();
  const auto& move = std::get<MovePathPoint>(*attach);
  EXPECT_EQ(move.index, 0);
  EXPECT_NE(move.position, sol.muscle().points[0].position);
  // A folder without the bone files: refused, naming the segment.
  EXPECT_FALSE(sol.boneAttachment(0, "/nonexistent", &error).has_value());
  EXPECT_TRUE(error.startsWith(QStringLiteral("Cannot attach to the bone of tibia: ")))
      << error.toStdString();
}

TEST(MuscleEditorLogic, RestoreReturnsTheMuscleAsLoaded) {
  QString error;
  Model edited = applied(*muscle("SOL").parameterEdit(0, QStringLiteral("100"), &error));
  const MuscleEditorLogic logic(edited, edited.find_muscle("SOL"));
  EXPECT_EQ(logic.parameterText(0), QStringLiteral("100"));
  apply_operation(edited, shippedModel(), logic.restore());
  EXPECT_EQ(edited.parameter(edited.find_muscle("SOL"), MuscleParameter::MaxForce), 2839.0);
}
