// One step of the undo stack: one or several surgical operations. redo applies
// them to the document's SurgerySession (the first time) or redoes them there,
// undo undoes them there, so the undo stack and the procedure log never disagree;
// the document's State follows by the session's one rule. A single edit, a tool's
// several operations (ModelSession::applyAsOneStep) and a script's edits of the
// document are all such a step.
#pragma once

#include <QUndoCommand>
#include <vector>

#include "reconsim/sdk/ModelChange.h"
#include "reconsim/surgery/Operation.h"

namespace reconsim::gui {

class DocumentSession;

class OperationCommand : public QUndoCommand {
 public:
  // `operations` must apply, in order, to the document's model as it is now (the
  // document checks that first). `text` is what Edit > Undo shows; `change` what
  // tools hear after each redo and undo.
  OperationCommand(DocumentSession* document, std::vector<Operation> operations,
                   const QString& text, const sdk::ModelChange& change);

  void redo() override;
  void undo() override;

 private:
  DocumentSession* document_;
  std::vector<Operation> operations_;
  sdk::ModelChange change_;
  bool applied_ = false;
};

}  // namespace reconsim::gui
