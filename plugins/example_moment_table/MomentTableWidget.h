// The table: one row per muscle, its moment arm (cm) and moment (N m) about the
// coordinate chosen above it, at the session's pose.
#pragma once

#include <QWidget>

class QComboBox;
class QTableWidget;

namespace reconsim::sdk {
class ModelSession;
}

namespace moment_table {

class MomentTableWidget : public QWidget {
  Q_OBJECT

 public:
  explicit MomentTableWidget(reconsim::sdk::ModelSession* session, QWidget* parent = nullptr);

  QTableWidget* table() const { return table_; }
  QComboBox* coordinateBox() const { return coordinateBox_; }

 private:
  void rebuild();  // a new model: coordinates and rows
  void refresh();  // the numbers at the pose

  reconsim::sdk::ModelSession* session_;
  QComboBox* coordinateBox_;
  QTableWidget* table_;
};

}  // namespace moment_table
