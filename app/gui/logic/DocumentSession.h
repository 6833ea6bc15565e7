// One open model: its surgery session (the procedure log), the undo stack over
// it, the current pose and the selection. The host's implementation of
// ModelSession for one document; no widgets, so it is tested without a window.
#pragma once

#include <QString>
#include <QUndoStack>
#include <memory>
#include <vector>

#include "reconsim/sdk/ModelSession.h"
#include "reconsim/surgery/SurgerySession.h"

namespace reconsim::gui {

class DocumentSession : public sdk::ModelSession {
  Q_OBJECT

 public:
  // Reads a .jnt file or a folder holding one (and its muscle file); throws
  // reconsim::ParseError (a std::exception) on any problem in the files.
  // `boneCutter` cuts the bones of the document's osteotomies (the host passes
  // GuiOptions::boneCutter); without one they stay whole.
  static std::unique_ptr<DocumentSession> open(const QString& path,
                                               const QString& musclePath = QString(),
                                               SegmentBoneCutter boneCutter = {});
  DocumentSession(Model model, QString jointFile, QString muscleFile,
                  SegmentBoneCutter boneCutter = {});
  ~DocumentSession() override;

  // ModelSession
  bool hasModel() const override { return true; }
  const Model& model() const override { return surgery_.model(); }
  const State& state() const override { return state_; }
  QString modelName() const override;
  QString modelFolder() const override;
  void setCoordinate(int coordinate, double value) override;
  bool apply(const Operation& operation, QString* error = nullptr) override;
  int selectedMuscle() const override { return selectedMuscle_; }
  int selectedPathPoint() const override { return selectedPoint_; }
  void setSelection(int muscle, int pathPoint = -1) override;
  void reportProblem(const QString& toolId, const QString& message) override;
  bool applyAsOneStep(const std::vector<Operation>& operations, const QString& label,
                      QString* error = nullptr) override;
  const Model& loadedModel() const override { return surgery_.original(); }
  QUndoStack* undoStack() override { return &undoStack_; }
  std::vector<Operation> operations() const override { return surgery_.operations(); }
  // The procedure so far as a Lua script (SurgerySession::procedure).
  QString procedure() const override;

  // A script's operations on this document (its run of rs.document()), as one
  // undo step named `text`, as applyAsOneStep does; tools then hear of a change of
  // everything, since a script may have changed any part.
  bool applyScript(const std::vector<Operation>& operations, const QString& text,
                   QString* error = nullptr);

  const SurgerySession& surgery() const { return surgery_; }
  QString jointFile() const { return jointFile_; }
  QString muscleFile() const { return muscleFile_; }
  // The files the procedure log starts from (the model as opened, before any
  // edit): what an exported procedure loads. Saving does not change them; a model
  // restored from a crash has none (its start is the autosave, now gone).
  QString originJointFile() const { return originJointFile_; }
  QString originMuscleFile() const { return originMuscleFile_; }
  // A document id unique in this process (autosave folders are named by it).
  int serial() const { return serial_; }

  // Modified since it was opened or last saved (also when restored from a crash).
  bool isModified() const;
  void setModified(bool modified);

  // Writes the model beside its joint file (or to `jointFile` as DIR/BASE.jnt and
  // DIR/BASE.msl), each through a temporary file and a rename, so that a failed
  // save leaves the old files as they were. Throws std::exception with a message
  // for the user; on success the document is clean and named by the new files.
  void save();
  void saveAs(const QString& jointFile);

  // For a restored document: its files are where the user had them, while the
  // model came from the recovery folder.
  void setFiles(const QString& jointFile, const QString& muscleFile);

 signals:
  void modifiedChanged(bool modified);

 private:
  friend class OperationCommand;
  // The undo step's work (OperationCommand): the operations applied the first time
  // or redone, or undone, on the surgery session, the pose following by its one
  // rule (SurgerySession::apply(op, state)); then the selection is kept valid, the
  // pose evaluated and `change` announced.
  void redoOperations(const std::vector<Operation>& operations, bool firstTime,
                      const sdk::ModelChange& change);
  void undoOperations(std::size_t count, const sdk::ModelChange& change);
  void edited(const sdk::ModelChange& change);
  // Whether `operations` apply in order (tried on a copy of the session); the
  // parts they change in `parts` when given, a message in `error` when not.
  bool tryOperations(const std::vector<Operation>& operations, std::vector<ModelPart>* parts,
                     QString* error) const;
  // The operations' Lua lines, joined: the label of a step given none.
  QString luaLines(const std::vector<Operation>& operations) const;

  void reevaluate();
  // A save over the files the edits start from: they hold the start no more.
  void forgetOriginIfOverwritten(const QString& jointFile, const QString& muscleFile);

  SurgerySession surgery_;
  State state_;
  QUndoStack undoStack_;
  QString jointFile_;
  QString muscleFile_;
  QString originJointFile_;
  QString originMuscleFile_;
  int selectedMuscle_ = -1;
  int selectedPoint_ = -1;
  bool forcedModified_ = false;
  int serial_ = 0;
};

}  // namespace reconsim::gui
