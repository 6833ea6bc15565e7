// A surgical operation on QUndoStack: redo applies it to the document's
// SurgerySession (the first time) or redoes it there, undo undoes it there, so
// the undo stack and the procedure log never disagree.
#pragma once

#include <QUndoCommand>

#include "reconsim/surgery/SurgerySession.h"

namespace reconsim::gui {

class DocumentSession;

class OperationCommand : public QUndoCommand {
 public:
  // `operation` must have been validated against the document's model.
  OperationCommand(DocumentSession* document, SurgerySession* surgery, Operation operation);

  void redo() override;
  void undo() override;

 private:
  DocumentSession* document_;
  SurgerySession* surgery_;
  Operation operation_;
  ModelPart part_;
  bool applied_ = false;
};

}  // namespace reconsim::gui
