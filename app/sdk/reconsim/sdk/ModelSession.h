// The host's side of a tool: the one model a tool works on (the current
// document), its evaluated pose, the selection, and the only ways to change them.
//
// Units: coordinate values are SI (radians for rotational coordinates, metres for
// translational ones); widgets convert to degrees at their edge.
//
// A tool keeps its own data private and changes the public model only through
// apply(), so that every edit is undoable and lands in the procedure log (and so
// in the Lua procedure the host can export). Pose changes (setCoordinate) are not
// edits: they are what dragging a slider does; a tool that wants a pose recorded
// applies a SetCoordinate operation, which undoes like any other edit.
#pragma once

#include <QObject>
#include <QString>
#include <vector>

#include "reconsim/model/Model.h"
#include "reconsim/model/State.h"
#include "reconsim/sdk/ModelChange.h"
#include "reconsim/sdk/SdkExport.h"
#include "reconsim/surgery/Operation.h"

class QUndoStack;

namespace reconsim::sdk {

class RECONSIM_SDK_EXPORT ModelSession : public QObject {
  Q_OBJECT

 public:
  explicit ModelSession(QObject* parent = nullptr);
  ~ModelSession() override;

  // Whether there is a model at all (the host may have every document closed);
  // model() and state() must not be called otherwise.
  virtual bool hasModel() const = 0;
  virtual const reconsim::Model& model() const = 0;
  // The current pose, evaluated by evaluate_pose(): lengths, forces, moment arms.
  virtual const reconsim::State& state() const = 0;
  virtual QString modelName() const = 0;
  // The folder of the model's joint file (bone files are found from there).
  virtual QString modelFolder() const = 0;

  // Moves the pose (not undoable, not recorded); the value is clamped to the
  // coordinate's range when the coordinate is clamped. Emits poseChanged().
  virtual void setCoordinate(int coordinate, double value) = 0;

  // Applies an undoable edit through the document's undo stack and procedure log.
  // On an invalid operation returns false, leaves the model unchanged and sets
  // `error` (when given) to a message for the user.
  virtual bool apply(const reconsim::Operation& operation, QString* error = nullptr) = 0;

  // The selection shared by all tools: a muscle (-1: none) and one of its path
  // points (0-based, -1: the whole muscle).
  virtual int selectedMuscle() const = 0;
  virtual int selectedPathPoint() const = 0;
  virtual void setSelection(int muscle, int pathPoint = -1) = 0;

  // A tool reports a problem it cannot show itself (the host's status bar and
  // Help > Plugins list it).
  virtual void reportProblem(const QString& toolId, const QString& message) = 0;

  // Since API 1.2 (declared after the 1.1 calls, so that a 1.1 plugin's calls
  // keep their places).

  // Several edits as one undo step named `label`, the text Edit > Undo shows (say
  // what the surgeon did: "Lengthen SOL tendon by 1 cm"; empty: the operations'
  // Lua lines). They are first tried in order on a copy of the model: when one
  // does not apply, returns false, sets `error` (when given) and changes nothing.
  // Otherwise each is in the procedure log, in order, and one undo takes them all
  // back (one redo applies them again); tools hear one modelChanged: the part they
  // all change, or Everything. No operations: nothing happens, true.
  virtual bool applyAsOneStep(const std::vector<reconsim::Operation>& operations,
                              const QString& label, QString* error = nullptr) = 0;
  // The model as it was opened, before any edit: what the Restore operations go
  // back to, and what the procedure starts from. Only with hasModel().
  virtual const reconsim::Model& loadedModel() const = 0;
  // The model's undo stack, to show (a QUndoView), undo, redo and read its step
  // texts; nullptr without a model. Edits go through apply() and applyAsOneStep(),
  // never as commands a tool pushes itself: those would bypass the procedure log.
  virtual QUndoStack* undoStack() = 0;
  // The procedure so far: the applied operations (not those undone) in order,
  // which replayed on loadedModel() give model(); and the same as Lua lines on `m`
  // (what File > Export procedure writes the edits as). Empty without a model.
  virtual std::vector<reconsim::Operation> operations() const = 0;
  virtual QString procedure() const = 0;

 signals:
  void modelChanged(const reconsim::sdk::ModelChange& change);
  void poseChanged();
  void selectionChanged();
  void modelOpened();
  void modelClosed();
};

}  // namespace reconsim::sdk
