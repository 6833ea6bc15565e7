#include "gui/logic/OperationCommand.h"

#include "gui/logic/DocumentSession.h"

namespace reconsim::gui {

OperationCommand::OperationCommand(DocumentSession* document, std::vector<Operation> operations,
                                   const QString& text, const sdk::ModelChange& change)
    : document_(document), operations_(std::move(operations)), change_(change) {
  setText(text);
}

void OperationCommand::redo() {
  document_->redoOperations(operations_, !applied_, change_);
  applied_ = true;
}

void OperationCommand::undo() {
  document_->undoOperations(operations_.size(), change_);
}

}  // namespace reconsim::gui
