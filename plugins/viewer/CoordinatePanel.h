// A slider and a spin box per coordinate (degrees for rotational coordinates,
// millimetres for translational ones). Dragging a slider moves the pose; letting
// go, or entering a value, records it as an undoable SetCoordinate.
#pragma once

#include <QWidget>
#include <vector>

class QDoubleSpinBox;
class QSlider;

namespace reconsim::sdk {
class ModelSession;
}

namespace reconsim::viewer {

class CoordinatePanel : public QWidget {
  Q_OBJECT

 public:
  explicit CoordinatePanel(sdk::ModelSession* session, QWidget* parent = nullptr);

  // Makes the rows for the session's model (after a new model).
  void rebuild();
  // Shows the session's pose.
  void showPose();
  // Records the coordinate's current pose value as an operation.
  void commit(int coordinate);

  QSlider* slider(int coordinate) const;
  QDoubleSpinBox* spinBox(int coordinate) const;

 private:
  struct Row {
    QSlider* slider = nullptr;
    QDoubleSpinBox* spin = nullptr;
    double scale = 1.0;  // display units per SI unit
  };
  sdk::ModelSession* session_;
  std::vector<Row> rows_;
  bool updating_ = false;
};

}  // namespace reconsim::viewer
