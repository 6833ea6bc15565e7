// The tree of one model: segments, joints, coordinates, and muscles by group.
// Clicking a muscle selects it in the document's session.
#pragma once

#include <QTreeWidget>

namespace reconsim::gui {

class DocumentSession;

class ModelBrowser : public QTreeWidget {
  Q_OBJECT

 public:
  explicit ModelBrowser(DocumentSession* document, QWidget* parent = nullptr);

  void rebuild();

 private:
  void showSelection();

  DocumentSession* document_;
  bool updating_ = false;
};

}  // namespace reconsim::gui
