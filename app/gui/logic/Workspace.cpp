#include "gui/logic/Workspace.h"

#include <algorithm>

namespace reconsim::gui {

Workspace::Workspace(QObject* parent) : QObject(parent) {}

Workspace::~Workspace() {
  current_ = nullptr;
  documents_.clear();
}

DocumentSession* Workspace::add(std::unique_ptr<DocumentSession> document) {
  DocumentSession* d = document.get();
  documents_.push_back(std::move(document));
  emit documentAdded(d);
  setCurrent(d);
  return d;
}

void Workspace::close(DocumentSession* document) {
  auto it = std::find_if(documents_.begin(), documents_.end(),
                         [&](const auto& d) { return d.get() == document; });
  if (it == documents_.end()) return;
  emit documentClosing(document);
  std::unique_ptr<DocumentSession> closing = std::move(*it);
  documents_.erase(it);
  if (current_ == document) {
    current_ = nullptr;
    setCurrent(documents_.empty() ? nullptr : documents_.back().get());
  }
}

void Workspace::setCurrent(DocumentSession* document) {
  if (document == current_ && document) return;
  current_ = document;
  emit currentChanged(document);
}

}  // namespace reconsim::gui
