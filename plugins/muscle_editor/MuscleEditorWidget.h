// The muscle editor (section 3.3): choose a muscle from its group's menu or by
// picking it in the model viewer (the session's selection), see its path points
// (segment, x, y, z, range) and edit them: move by typing or by steps, attach to
// the bone, add, delete, change a point's segment (a tendon transfer), set or
// clear its range; edit the muscle's parameters; restore it as loaded. Every edit
// is an operation through the session (undoable, logged).
//
// Units at this edge: millimetres for positions and lengths, degrees for angles
// (pennation, a rotational coordinate's range), newtons for force.
//
// What the fields show and what an edit becomes is MuscleEditorLogic's; this widget
// shows it and forwards the operations.
#pragma once

#include <QString>
#include <QWidget>
#include <array>
#include <optional>
#include <vector>

#include "MuscleEditorLogic.h"
#include "reconsim/surgery/Operation.h"

class QComboBox;
class QDoubleSpinBox;
class QGridLayout;
class QGroupBox;
class QLayout;
class QLabel;
class QLineEdit;
class QPushButton;
class QTableWidget;

namespace reconsim::sdk {
class ModelSession;
struct ModelChange;
}  // namespace reconsim::sdk

namespace reconsim::muscle_editor {

class MuscleEditorWidget : public QWidget {
  Q_OBJECT

 public:
  explicit MuscleEditorWidget(sdk::ModelSession* session, QWidget* parent = nullptr);

  // The muscle shown (index into the model's muscles; -1: none).
  int currentMuscle() const;
  Q_INVOKABLE bool selectMuscle(const QString& name);
  // The selected rows of the point table, in order (0-based point indices).
  std::vector<int> selectedPoints() const;

 private:
  // The constructor's parts, top to bottom.
  QLayout* buildMusclePicker();        // group and muscle menus, Restore
  QTableWidget* buildPointTable();     // the path points
  QGroupBox* buildPointControls();     // segment, position, steps, add, delete, attach
  void addStepButtons(QGridLayout* grid, QWidget* group);
  QGroupBox* buildRangeControls();     // the current point's range
  QGroupBox* buildParameterFields();   // peak force, lengths, pennation, activation
  QGroupBox* buildWrapControls();      // the muscle's wraps, add and remove one
  void connectChoosers();              // menus, table and segment
  void connectSession();

  void onModelChanged(const sdk::ModelChange& change);
  void onSessionSelection();
  void rebuildLists();     // group and muscle menus, coordinates, segments
  void fillMuscleCombo();  // the muscles of the chosen group
  void showMuscle();       // the table and fields for the current muscle
  void showPointFields();  // the current point's fields
  void onTableSelection();
  // The logic of the current muscle; only when currentMuscle() >= 0.
  MuscleEditorLogic logic() const;
  bool apply(const Operation& operation);
  bool applyOrShow(const std::optional<Operation>& edit, const QString& error);
  void showError(const QString& message);
  int currentPoint() const;

  void commitTypedPosition();
  void stepSelected(int axis, int direction);
  void changeSegment(int segment);
  void addPoint();
  void deletePoint();
  void attachToBone();
  void setRange();
  void clearRange();
  void commitParameter(int parameter);
  void restoreMuscle();
  void showWraps();  // the wrap table and the objects that can be added
  void addWrap();
  void removeWrap();

  sdk::ModelSession* session_;
  QComboBox* groupBox_;
  QComboBox* muscleBox_;
  QTableWidget* table_;
  QComboBox* segmentBox_;
  std::array<QLineEdit*, 3> positionEdits_{};
  QDoubleSpinBox* stepSize_;
  QPushButton* attachButton_;
  QComboBox* rangeCoordinate_;
  QLineEdit* rangeMin_;
  QLineEdit* rangeMax_;
  QLabel* rangeUnit_;
  std::array<QLineEdit*, MuscleEditorLogic::kParameterCount> parameterEdits_{};
  QTableWidget* wrapTable_;
  QComboBox* wrapObject_;
  QComboBox* wrapMethod_;
  QLineEdit* wrapFirst_;
  QLineEdit* wrapLast_;
  QLabel* message_;
  int shownMuscle_ = -1;   // the muscle the table shows
  bool updating_ = false;  // filling widgets: their signals are not the user's
};

}  // namespace reconsim::muscle_editor
