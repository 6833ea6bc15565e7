// What a tool sees of the host's session, as docs/plugins.md promises it: the order
// of the signals after an edit, an undo, a pose change and a change of the muscle
// list; that state() is already evaluated when a signal fires; what becomes of the
// selection; and the thread the signals come on. Tried on the host's own session of
// one document (no widgets, so no display is needed).
#include <gtest/gtest.h>

#include <QThread>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "gui/logic/DocumentSession.h"
#include "reconsim/model/Evaluation.h"
#include "reconsim/sdk/ModelChange.h"
#include "reconsim/surgery/Operation.h"

namespace reconsim::gui {
namespace {

using Kind = sdk::ModelChange::Kind;

std::string kindName(Kind kind) {
  switch (kind) {
    case Kind::Muscle:
      return "Muscle";
    case Kind::Joint:
      return "Joint";
    case Kind::Function:
      return "Function";
    case Kind::Coordinate:
      return "Coordinate";
    case Kind::MuscleList:
      return "MuscleList";
    case Kind::Everything:
      return "Everything";
    case Kind::Kinematics:
      return "Kinematics";
  }
  return "?";
}

// Records each signal, and checks at each one that the session's state is the
// model's pose evaluated afresh and that the signal came on the test's thread.
class SignalLog {
 public:
  explicit SignalLog(sdk::ModelSession& session) : session_(session) {
    QObject::connect(&session, &sdk::ModelSession::modelChanged, [this](const sdk::ModelChange& c) {
      note("modelChanged " + kindName(c.kind) + " " + std::to_string(c.index));
    });
    QObject::connect(&session, &sdk::ModelSession::poseChanged, [this] { note("poseChanged"); });
    QObject::connect(&session, &sdk::ModelSession::selectionChanged,
                     [this] { note("selectionChanged"); });
  }

  std::vector<std::string> take() {
    std::vector<std::string> taken;
    taken.swap(events_);
    return taken;
  }
  int staleStates() const { return stale_; }
  int otherThreads() const { return otherThread_; }

 private:
  void note(const std::string& event) {
    events_.push_back(event);
    if (QThread::currentThread() != thread_) ++otherThread_;
    // The state a slot reads must be what evaluating the current model at the
    // current pose gives.
    const Model& model = session_.model();
    const State& state = session_.state();
    State fresh(model);
    fresh.q = state.q;
    evaluate_pose(model, fresh);
    if (state.muscles.size() != model.muscles.size()) {
      ++stale_;
      return;
    }
    for (std::size_t m = 0; m < model.muscles.size(); ++m) {
      if (std::abs(state.muscles[m].tendon_force - fresh.muscles[m].tendon_force) > 1e-9 ||
          std::abs(state.muscles[m].muscle_tendon_length - fresh.muscles[m].muscle_tendon_length) >
              1e-12) {
        ++stale_;
        return;
      }
    }
  }

  sdk::ModelSession& session_;
  QThread* thread_ = QThread::currentThread();
  std::vector<std::string> events_;
  int stale_ = 0;
  int otherThread_ = 0;
};

class SessionSignals : public ::testing::Test {
 protected:
  void SetUp() override {
    document_ = DocumentSession::open(QStringLiteral(RECONSIM_SOURCE_DIR) +
                                      QStringLiteral("/resources/models/lower_limb_1990"));
    log_ = std::make_unique<SignalLog>(*document_);
  }
  int muscle(const char* name) const { return document_->model().find_muscle(name); }

  std::unique_ptr<DocumentSession> document_;
  std::unique_ptr<SignalLog> log_;
};

TEST_F(SessionSignals, AnEditThenItsUndoEachEmitModelChangedThenPoseChanged) {
  const int sol = muscle("SOL");
  ASSERT_GE(sol, 0);
  // Dorsiflexed, so that the soleus carries force and a longer tendon shows.
  document_->setCoordinate(document_->model().find_coordinate("ankle_angle"), 0.3);
  log_->take();
  const double forceBefore = document_->state().muscles[sol].tendon_force;
  QString error;
  ASSERT_TRUE(document_->apply(ChangeTendonLength{"SOL", 0.01}, &error)) << error.toStdString();
  const std::string change = "modelChanged Muscle " + std::to_string(sol);
  EXPECT_EQ(log_->take(), (std::vector<std::string>{change, "poseChanged"}));
  EXPECT_NE(document_->state().muscles[sol].tendon_force, forceBefore);

  document_->undoStack()->undo();
  EXPECT_EQ(log_->take(), (std::vector<std::string>{change, "poseChanged"}));
  EXPECT_DOUBLE_EQ(document_->state().muscles[sol].tendon_force, forceBefore);
  document_->undoStack()->redo();
  EXPECT_EQ(log_->take(), (std::vector<std::string>{change, "poseChanged"}));

  EXPECT_EQ(log_->staleStates(), 0);
  EXPECT_EQ(log_->otherThreads(), 0);
}

TEST_F(SessionSignals, AScriptsEditsAreOneChangeOfEverythingAndSoIsTheirUndo) {
  const std::vector<Operation> edits{ChangeTendonLength{"SOL", 0.01},
                                     ChangeTendonLength{"MEDGAS", 0.01}};
  QString error;
  ASSERT_TRUE(document_->applyScript(edits, QStringLiteral("two tendons"), &error))
      << error.toStdString();
  const std::vector<std::string> everything{"modelChanged Everything -1", "poseChanged"};
  EXPECT_EQ(log_->take(), everything);
  document_->undoStack()->undo();
  EXPECT_EQ(log_->take(), everything);
  EXPECT_EQ(log_->staleStates(), 0);
}

TEST_F(SessionSignals, APoseChangeEmitsPoseChangedAloneAndAnInvalidEditNothing) {
  const int knee = document_->model().find_coordinate("knee_angle");
  ASSERT_GE(knee, 0);
  document_->setCoordinate(knee, -0.5);
  EXPECT_EQ(log_->take(), (std::vector<std::string>{"poseChanged"}));
  EXPECT_DOUBLE_EQ(document_->state().q[knee], -0.5);

  QString error;
  EXPECT_FALSE(document_->apply(ChangeTendonLength{"NO_SUCH_MUSCLE", 0.01}, &error));
  EXPECT_FALSE(error.isEmpty());
  EXPECT_TRUE(log_->take().empty());
  EXPECT_EQ(log_->staleStates(), 0);
}

TEST_F(SessionSignals, SelectionIsAnIndexKeptOrClearedWithoutASignalWhenMusclesGo) {
  const int count = static_cast<int>(document_->model().muscles.size());
  const int last = count - 1;
  document_->setSelection(last, 0);
  EXPECT_EQ(log_->take(), (std::vector<std::string>{"selectionChanged"}));
  document_->setSelection(last, 0);  // the same again: no signal
  EXPECT_TRUE(log_->take().empty());

  // Removing the last muscle leaves the selection past the end: it is cleared,
  // and the tool hears only of the muscle list.
  const std::string lastName = document_->model().muscles[last].name;
  ASSERT_TRUE(document_->apply(RemoveMuscle{lastName}));
  EXPECT_EQ(log_->take(), (std::vector<std::string>{"modelChanged MuscleList -1", "poseChanged"}));
  EXPECT_EQ(document_->selectedMuscle(), -1);
  EXPECT_EQ(document_->selectedPathPoint(), -1);
  document_->undoStack()->undo();
  EXPECT_EQ(log_->take(), (std::vector<std::string>{"modelChanged MuscleList -1", "poseChanged"}));
  EXPECT_EQ(document_->selectedMuscle(), -1);  // not given back by the undo

  // A selection still in range keeps its number, which may now be another muscle.
  document_->setSelection(5);
  log_->take();
  const std::string sixth = document_->model().muscles[6].name;
  ASSERT_TRUE(document_->apply(RemoveMuscle{document_->model().muscles[0].name}));
  EXPECT_EQ(log_->take(), (std::vector<std::string>{"modelChanged MuscleList -1", "poseChanged"}));
  EXPECT_EQ(document_->selectedMuscle(), 5);
  EXPECT_EQ(document_->model().muscles[5].name, sixth);
  EXPECT_EQ(log_->staleStates(), 0);
}

}  // namespace
}  // namespace reconsim::gui
