// What one script run did to a document, as one step of its undo stack: the
// operations the script applied to rs.document(), in order. redo applies them to
// the document's SurgerySession (the first time) or redoes them there, undo
// undoes them there, so that the undo stack and the procedure log never disagree
// (as OperationCommand does for a single edit).
#pragma once

#include <QUndoCommand>
#include <vector>

#include "reconsim/surgery/SurgerySession.h"

namespace reconsim::gui {

class DocumentSession;

class ScriptCommand : public QUndoCommand {
 public:
  // `operations` must apply, in order, to the document's model as it is now
  // (DocumentSession::applyScript checks that first).
  ScriptCommand(DocumentSession* document, SurgerySession* surgery,
                std::vector<Operation> operations, const QString& text);

  void redo() override;
  void undo() override;

 private:
  DocumentSession* document_;
  SurgerySession* surgery_;
  std::vector<Operation> operations_;
  bool applied_ = false;
};

}  // namespace reconsim::gui
