#include "gui/logic/ActiveSession.h"

#include <stdexcept>

#include "gui/logic/DocumentSession.h"
#include "gui/logic/ProblemLog.h"
#include "gui/logic/Workspace.h"

namespace reconsim::gui {

ActiveSession::ActiveSession(Workspace* workspace, QObject* parent)
    : ModelSession(parent), workspace_(workspace) {
  connect(workspace_, &Workspace::currentChanged, this, &ActiveSession::follow);
  follow(workspace_->current());
}

void ActiveSession::follow(DocumentSession* document) {
  if (document == document_ && document) return;
  for (const auto& c : connections_) disconnect(c);
  connections_.clear();
  const bool had = document_ != nullptr;
  document_ = document;
  if (!document_) {
    if (had) guarded(QStringLiteral("modelClosed"), [this] { emit modelClosed(); });
    return;
  }
  // Forwarded signals are emitted inside the document's guarded emits, so an
  // exception from a tool's slot is caught there.
  connections_.push_back(
      connect(document_, &ModelSession::modelChanged, this, &ModelSession::modelChanged));
  connections_.push_back(
      connect(document_, &ModelSession::poseChanged, this, &ModelSession::poseChanged));
  connections_.push_back(
      connect(document_, &ModelSession::selectionChanged, this, &ModelSession::selectionChanged));
  guarded(QStringLiteral("modelOpened"), [this] {
    emit modelOpened();
    emit modelChanged(sdk::ModelChange{sdk::ModelChange::Kind::Everything, -1});
    emit poseChanged();
    emit selectionChanged();
  });
}

bool ActiveSession::hasModel() const {
  return document_ != nullptr;
}

const Model& ActiveSession::model() const {
  if (!document_) throw std::logic_error("no model is open");
  return document_->model();
}

const State& ActiveSession::state() const {
  if (!document_) throw std::logic_error("no model is open");
  return document_->state();
}

QString ActiveSession::modelName() const {
  return document_ ? document_->modelName() : QString();
}

QString ActiveSession::modelFolder() const {
  return document_ ? document_->modelFolder() : QString();
}

void ActiveSession::setCoordinate(int coordinate, double value) {
  if (document_) document_->setCoordinate(coordinate, value);
}

bool ActiveSession::apply(const Operation& operation, QString* error) {
  if (!document_) {
    if (error) *error = QStringLiteral("no model is open");
    return false;
  }
  return document_->apply(operation, error);
}

int ActiveSession::selectedMuscle() const {
  return document_ ? document_->selectedMuscle() : -1;
}

int ActiveSession::selectedPathPoint() const {
  return document_ ? document_->selectedPathPoint() : -1;
}

void ActiveSession::setSelection(int muscle, int pathPoint) {
  if (document_) document_->setSelection(muscle, pathPoint);
}

void ActiveSession::reportProblem(const QString& toolId, const QString& message) {
  ProblemLog::instance().report(toolId, message);
}

bool ActiveSession::applyAsOneStep(const std::vector<Operation>& operations, const QString& label,
                                   QString* error) {
  if (!document_) {
    if (error) *error = QStringLiteral("no model is open");
    return false;
  }
  return document_->applyAsOneStep(operations, label, error);
}

const Model& ActiveSession::loadedModel() const {
  if (!document_) throw std::logic_error("no model is open");
  return document_->loadedModel();
}

QUndoStack* ActiveSession::undoStack() {
  return document_ ? document_->undoStack() : nullptr;
}

std::vector<Operation> ActiveSession::operations() const {
  return document_ ? document_->operations() : std::vector<Operation>{};
}

QString ActiveSession::procedure() const {
  return document_ ? document_->procedure() : QString();
}

}  // namespace reconsim::gui
