// The osteotomy tool's window: choose the bone (segment), place and orient the
// cutting plane and reposition the moving fragment by typing, see what moves (the
// joints and path points on the moving side, or why the plane is refused), a small
// drawing of the cut, and a live panel of a muscle group's summed moment about a
// coordinate and each member's length change, before and after, at the current
// pose. A 3D view shows the bone cut, the moving fragment where it goes, and takes
// drags of the plane and of the fragment, which the tool types into its fields.
// Apply is one undoable Osteotomy operation through the session.
//
// Units at this edge: millimetres for points and the translation, degrees for the
// angle; the plane normal and the rotation axis are directions (any length but zero),
// all in the cut segment's frame.
#pragma once

#include <Eigen/Geometry>
#include <QString>
#include <QWidget>
#include <array>
#include <optional>

#include "reconsim/surgery/Operation.h"

class QComboBox;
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

namespace reconsim::osteotomy {

class OsteotomyPreview;
class OsteotomyView3D;

class OsteotomyWidget : public QWidget {
  Q_OBJECT

 public:
  explicit OsteotomyWidget(sdk::ModelSession* session, QWidget* parent = nullptr);

  // The operation the fields describe, or nothing (and `error` set) when a field is
  // not a number or no bone is chosen. Not yet validated against the model.
  std::optional<Osteotomy> typedOsteotomy(QString* error = nullptr) const;

  // The live panel's numbers (SI), for tests: NaN when the panel shows none.
  Q_INVOKABLE double momentBefore() const { return momentBefore_; }
  Q_INVOKABLE double momentAfter() const { return momentAfter_; }
  // The muscle's length after minus before (m); NaN when the table does not list it.
  Q_INVOKABLE double lengthChange(const QString& muscle) const;

 private:
  // The constructor's parts, top to bottom.
  QLayout* buildBonePicker();            // the bone and Center plane
  QGroupBox* buildPlaneFields();         // point, normal, moving side, what moves
  QGroupBox* buildRepositionFields();    // translation and rotation of the fragment
  QGroupBox* buildEffectPanel();         // moment and lengths before and after
  void connectFields();
  void connectSession();

  void onModelChanged(const sdk::ModelChange& change);
  void rebuildLists();       // segments, groups, coordinates
  void placeDefaultPlane();  // halfway between the bone's joints, normal along it
  void loadBones();          // the chosen segment's surfaces into the 3D view
  void refresh();            // plan, previews and panel for the fields
  void refreshView3D(const std::optional<Osteotomy>& op, const QString& whyNot);
  // A drag in the 3D view, typed into the fields.
  void typeDraggedPlane(const Eigen::Vector3d& point, const Eigen::Vector3d& normal);
  void typeDraggedFragment(const Eigen::Isometry3d& moved);
  void refreshEffect(const Osteotomy& op);
  void clearEffect();
  void chooseGroup();
  void applyOsteotomy();

  sdk::ModelSession* session_;
  QComboBox* segmentBox_;
  std::array<QLineEdit*, 3> pointEdits_{};
  std::array<QLineEdit*, 3> normalEdits_{};
  QComboBox* movingBox_;
  QLabel* planLabel_;
  std::array<QLineEdit*, 3> translationEdits_{};
  std::array<QLineEdit*, 3> axisEdits_{};
  QLineEdit* angleEdit_;
  std::array<QLineEdit*, 3> pivotEdits_{};
  QPushButton* applyButton_;
  QLabel* message_;
  OsteotomyPreview* preview_;
  OsteotomyView3D* view3d_;
  QComboBox* groupBox_;
  QComboBox* coordinateBox_;
  QLabel* momentLabel_;
  QTableWidget* lengthTable_;
  double momentBefore_;
  double momentAfter_;
  bool updating_ = false;  // filling widgets: their signals are not the user's
};

}  // namespace reconsim::osteotomy
