#include "gui/logic/OperationCommand.h"

#include "gui/logic/DocumentSession.h"
#include "reconsim/surgery/SurgerySession.h"

namespace reconsim::gui {

OperationCommand::OperationCommand(DocumentSession* document, SurgerySession* surgery,
                                   Operation operation)
    : document_(document), surgery_(surgery), operation_(std::move(operation)) {
  part_ = part_changed_by(surgery_->model(), operation_);
  // The undo history shows the edit as its line of Lua: the same text the
  // exported procedure has.
  setText(QString::fromStdString(to_lua(surgery_->model(), operation_)));
}

void OperationCommand::redo() {
  if (!applied_) {
    surgery_->apply(operation_);
    applied_ = true;
  } else {
    surgery_->redo();
  }
  document_->modelEdited(part_);
}

void OperationCommand::undo() {
  surgery_->undo();
  document_->modelEdited(part_);
}

}  // namespace reconsim::gui
