#include "gui/logic/ScriptCommand.h"

#include "gui/logic/DocumentSession.h"

namespace reconsim::gui {

ScriptCommand::ScriptCommand(DocumentSession* document, SurgerySession* surgery,
                             std::vector<Operation> operations, const QString& text)
    : document_(document), surgery_(surgery), operations_(std::move(operations)) {
  setText(text);
}

void ScriptCommand::redo() {
  const DocumentSession::Defaults before = document_->coordinateDefaults();
  for (const Operation& op : operations_) {
    if (applied_) {
      surgery_->redo();
    } else {
      surgery_->apply(op);
    }
  }
  applied_ = true;
  document_->modelEditedByScript(before);
}

void ScriptCommand::undo() {
  const DocumentSession::Defaults before = document_->coordinateDefaults();
  for (std::size_t i = 0; i < operations_.size(); ++i) surgery_->undo();
  document_->modelEditedByScript(before);
}

}  // namespace reconsim::gui
