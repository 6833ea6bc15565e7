// The session every tool is given: it follows the workspace's current document,
// forwarding calls to it and its signals out. Switching documents is, for a tool,
// a model change of kind Everything (or modelClosed when none is left).
#pragma once

#include <QMetaObject>
#include <vector>

#include "reconsim/sdk/ModelSession.h"

namespace reconsim::gui {

class DocumentSession;
class Workspace;

class ActiveSession : public sdk::ModelSession {
  Q_OBJECT

 public:
  explicit ActiveSession(Workspace* workspace, QObject* parent = nullptr);

  bool hasModel() const override;
  const Model& model() const override;
  const State& state() const override;
  QString modelName() const override;
  QString modelFolder() const override;
  void setCoordinate(int coordinate, double value) override;
  bool apply(const Operation& operation, QString* error = nullptr) override;
  int selectedMuscle() const override;
  int selectedPathPoint() const override;
  void setSelection(int muscle, int pathPoint = -1) override;
  void reportProblem(const QString& toolId, const QString& message) override;
  bool applyAsOneStep(const std::vector<Operation>& operations, const QString& label,
                      QString* error = nullptr) override;
  const Model& loadedModel() const override;
  QUndoStack* undoStack() override;
  std::vector<Operation> operations() const override;
  QString procedure() const override;

  DocumentSession* document() const { return document_; }

 private:
  void follow(DocumentSession* document);

  Workspace* workspace_;
  DocumentSession* document_ = nullptr;
  std::vector<QMetaObject::Connection> connections_;
};

}  // namespace reconsim::gui
