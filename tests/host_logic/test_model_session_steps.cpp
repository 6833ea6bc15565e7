// A tool's several operations as one undo step (ModelSession::applyAsOneStep):
// the step undoes and redoes as one, Edit > Undo shows its readable label, the
// procedure holds each operation in order, and a step that does not apply changes
// nothing. Through the session a tool is given (ActiveSession) as through the
// document. Also the host's side of the one State rule: the document's pose after
// an edit is what a fresh State of the edited model gives.
#include <gtest/gtest.h>

#include <QUndoStack>
#include <memory>

#include "common/TestPaths.h"
#include "gui/logic/ActiveSession.h"
#include "gui/logic/DocumentSession.h"
#include "gui/logic/Workspace.h"
#include "reconsim/model/Evaluation.h"
#include "reconsim/model/ModelCompare.h"
#include "reconsim/model/Units.h"

namespace reconsim::gui {
namespace {

std::unique_ptr<DocumentSession> open_shipped_model() {
  return DocumentSession::open(QString::fromStdString(test::shipped_joint_file()));
}

// The Achilles lengthening of section 4.7 as a surgeon names it, in three edits.
std::vector<Operation> achilles_lengthening() {
  return {ChangeTendonLength{"SOL", 0.01}, ChangeTendonLength{"MEDGAS", 0.01},
          ChangeTendonLength{"LATGAS", 0.01}};
}

std::vector<std::string> lua_lines(const Model& model, const std::vector<Operation>& ops) {
  std::vector<std::string> lines;
  for (const Operation& op : ops) lines.push_back(to_lua(model, op));
  return lines;
}

double slack_length(const Model& model, const char* muscle) {
  return model.parameter(model.find_muscle(muscle), MuscleParameter::TendonSlackLength);
}

TEST(ModelSessionSteps, SeveralOperationsUndoAndRedoAsOneStepWithTheirLabel) {
  auto document = open_shipped_model();
  const Model loaded = document->model();
  int changes = 0;
  sdk::ModelChange last;
  QObject::connect(document.get(), &sdk::ModelSession::modelChanged,
                   [&](const sdk::ModelChange& change) {
                     ++changes;
                     last = change;
                   });

  QString error;
  ASSERT_TRUE(document->applyAsOneStep(achilles_lengthening(),
                                       QStringLiteral("Lengthen the Achilles tendon by 1 cm"),
                                       &error))
      << error.toStdString();
  QUndoStack* stack = document->undoStack();
  ASSERT_EQ(stack->count(), 1);
  EXPECT_EQ(stack->text(0), QStringLiteral("Lengthen the Achilles tendon by 1 cm"));
  EXPECT_EQ(stack->undoText(), QStringLiteral("Lengthen the Achilles tendon by 1 cm"));
  EXPECT_EQ(changes, 1);  // one step, one change: three muscles, so everything
  EXPECT_EQ(last.kind, sdk::ModelChange::Kind::Everything);
  for (const char* muscle : {"SOL", "MEDGAS", "LATGAS"}) {
    EXPECT_DOUBLE_EQ(slack_length(document->model(), muscle), slack_length(loaded, muscle) + 0.01)
        << muscle;
  }
  // The procedure holds each operation, in order, as its own Lua line.
  EXPECT_EQ(lua_lines(loaded, document->operations()), lua_lines(loaded, achilles_lengthening()));
  EXPECT_EQ(document->procedure().count(QStringLiteral("m:lengthen_tendon(")), 3);
  EXPECT_TRUE(compare_models(document->loadedModel(), loaded).empty());

  stack->undo();
  EXPECT_TRUE(compare_models(document->model(), loaded).empty());
  EXPECT_TRUE(document->operations().empty());
  EXPECT_EQ(stack->redoText(), QStringLiteral("Lengthen the Achilles tendon by 1 cm"));
  EXPECT_EQ(changes, 2);

  stack->redo();
  EXPECT_EQ(document->operations().size(), 3u);
  EXPECT_DOUBLE_EQ(slack_length(document->model(), "LATGAS"), slack_length(loaded, "LATGAS") + 0.01);
  EXPECT_EQ(changes, 3);
  EXPECT_EQ(stack->count(), 1);
}

TEST(ModelSessionSteps, OperationsOnOneMuscleAnnounceThatMuscle) {
  auto document = open_shipped_model();
  sdk::ModelChange last;
  QObject::connect(document.get(), &sdk::ModelSession::modelChanged,
                   [&](const sdk::ModelChange& change) { last = change; });
  const std::vector<Operation> ops{
      ChangeTendonLength{"SOL", 0.01},
      SetMuscleParameter{"SOL", MuscleParameter::MaxForce, 4000.0}};
  ASSERT_TRUE(document->applyAsOneStep(ops, QStringLiteral("Lengthen and strengthen SOL")));
  EXPECT_EQ(last.kind, sdk::ModelChange::Kind::Muscle);
  EXPECT_EQ(last.index, document->model().find_muscle("SOL"));
}

TEST(ModelSessionSteps, AStepThatDoesNotApplyChangesNothing) {
  auto document = open_shipped_model();
  const Model loaded = document->model();
  int changes = 0;
  QObject::connect(document.get(), &sdk::ModelSession::modelChanged, [&] { ++changes; });
  const std::vector<Operation> ops{ChangeTendonLength{"SOL", 0.01},
                                   ChangeTendonLength{"NOSUCH", 0.01}};
  QString error;
  EXPECT_FALSE(document->applyAsOneStep(ops, QStringLiteral("Lengthen two tendons"), &error));
  EXPECT_TRUE(error.contains(QStringLiteral("NOSUCH"))) << error.toStdString();
  EXPECT_EQ(document->undoStack()->count(), 0);
  EXPECT_EQ(changes, 0);
  EXPECT_TRUE(compare_models(document->model(), loaded).empty());
  EXPECT_TRUE(document->operations().empty());

  // No operations: nothing to undo.
  EXPECT_TRUE(document->applyAsOneStep({}, QStringLiteral("Nothing")));
  EXPECT_EQ(document->undoStack()->count(), 0);
}

TEST(ModelSessionSteps, AStepWithoutALabelShowsItsLuaLines) {
  auto document = open_shipped_model();
  const std::vector<Operation> ops{ChangeTendonLength{"SOL", 0.01}, Tenotomy{"GRA", true}};
  ASSERT_TRUE(document->applyAsOneStep(ops, QString()));
  EXPECT_EQ(document->undoStack()->text(0),
            QStringLiteral("m:lengthen_tendon(\"SOL\", 0.01); m:tenotomy(\"GRA\")"));
}

TEST(ModelSessionSteps, TheSessionAToolIsGivenForwardsToTheCurrentDocument) {
  Workspace workspace;
  ActiveSession session(&workspace);
  QString error;
  EXPECT_FALSE(session.applyAsOneStep(achilles_lengthening(), QStringLiteral("x"), &error));
  EXPECT_EQ(error, QStringLiteral("no model is open"));
  EXPECT_EQ(session.undoStack(), nullptr);
  EXPECT_TRUE(session.operations().empty());

  DocumentSession* document = workspace.add(open_shipped_model());
  ASSERT_TRUE(session.applyAsOneStep(achilles_lengthening(),
                                     QStringLiteral("Lengthen the Achilles tendon by 1 cm")));
  EXPECT_EQ(session.undoStack(), document->undoStack());
  EXPECT_EQ(session.undoStack()->undoText(), QStringLiteral("Lengthen the Achilles tendon by 1 cm"));
  EXPECT_EQ(session.operations().size(), 3u);
  EXPECT_EQ(session.procedure(), document->procedure());
  EXPECT_EQ(&session.loadedModel(), &document->loadedModel());
}

TEST(ModelSessionSteps, TheDocumentsPoseFollowsTheOneStateRule) {
  auto document = open_shipped_model();
  const int knee = document->model().find_coordinate("knee_angle");
  document->setCoordinate(knee, degrees_to_radians(-40.0));
  Osteotomy cut;
  cut.segment = "femur";
  cut.point = {0.0, -0.3, 0.0};
  cut.normal = {0.0, 1.0, 0.0};
  cut.angle = degrees_to_radians(20.0);
  ASSERT_TRUE(document->applyAsOneStep({cut, SetCoordinate{"ankle_angle", degrees_to_radians(5.0)}},
                                       QStringLiteral("Derotate the femur, ankle at 5 degrees")));
  const Model& model = document->model();
  const State& state = document->state();
  // Re-planned for the new segment; the dragged knee kept, the recorded ankle taken.
  EXPECT_EQ(state.segment_to_root.size(), model.segments.size());
  EXPECT_EQ(state.q[knee], degrees_to_radians(-40.0));
  EXPECT_EQ(state.q[model.find_coordinate("ankle_angle")], degrees_to_radians(5.0));
  State fresh(model);
  fresh.q = state.q;
  evaluate_pose(model, fresh);
  for (std::size_t m = 0; m < model.muscles.size(); ++m) {
    EXPECT_EQ(state.muscles[m].tendon_force, fresh.muscles[m].tendon_force) << model.muscles[m].name;
  }
  document->undoStack()->undo();
  EXPECT_EQ(document->state().segment_to_root.size(), document->model().segments.size());
  EXPECT_EQ(document->state().q[knee], degrees_to_radians(-40.0));
}

}  // namespace
}  // namespace reconsim::gui
