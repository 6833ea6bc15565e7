// The open documents and which one is current. Tools see the current one through
// ActiveSession; the main window shows every one.
#pragma once

#include <QObject>
#include <memory>
#include <vector>

#include "gui/logic/DocumentSession.h"

namespace reconsim::gui {

class Workspace : public QObject {
  Q_OBJECT

 public:
  explicit Workspace(QObject* parent = nullptr);
  ~Workspace() override;

  DocumentSession* add(std::unique_ptr<DocumentSession> document);  // becomes current
  void close(DocumentSession* document);

  const std::vector<std::unique_ptr<DocumentSession>>& documents() const { return documents_; }
  DocumentSession* current() const { return current_; }
  void setCurrent(DocumentSession* document);
  int count() const { return static_cast<int>(documents_.size()); }

 signals:
  void documentAdded(reconsim::gui::DocumentSession* document);
  void documentClosing(reconsim::gui::DocumentSession* document);
  void currentChanged(reconsim::gui::DocumentSession* document);  // nullptr: none left

 private:
  std::vector<std::unique_ptr<DocumentSession>> documents_;
  DocumentSession* current_ = nullptr;
};

}  // namespace reconsim::gui
