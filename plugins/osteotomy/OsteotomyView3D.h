// The osteotomy tool's 3D view, in the cut segment's frame (metres): the segment's
// bones cut by the plane, the fragment that stays in bone colour and the one that
// moves in orange, drawn where the typed repositioning puts it
// (x' = R (x - pivot) + pivot + t). Two VTK widgets edit the cut by dragging, one at a
// time (the plane and the fragment's box overlap at the cap): an implicit plane
// widget for the cutting plane (push it along its normal, turn its normal arrow,
// move its origin), and a box around the moving fragment that translates (its
// centre handle, or the middle button) and rotates (a face) but does not scale.
// A drag reports the plane or the fragment's transform to the tool, which types it
// into its fields; the tool's fields place both widgets again (setters never signal).
#pragma once

#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <QImage>
#include <QVariantList>
#include <QWidget>
#include <array>
#include <optional>
#include <vector>

#include "reconsim/model/BoneMesh.h"

class QLabel;
class QLayout;
class QToolButton;
class QVTKOpenGLNativeWidget;
class vtkActor;
class vtkBoxRepresentation;
class vtkBoxWidget2;
class vtkGenericOpenGLRenderWindow;
class vtkImplicitPlaneRepresentation;
class vtkImplicitPlaneWidget2;
class vtkObject;
class vtkRenderer;

namespace reconsim::osteotomy {

class OsteotomyView3D : public QWidget {
  Q_OBJECT

 public:
  enum class DragMode { Plane, Fragment };

  explicit OsteotomyView3D(QWidget* parent = nullptr);
  ~OsteotomyView3D() override;

  // The segment's bones, in its frame. Fits the camera when they differ from the last.
  void setBones(std::vector<BoneMesh> bones);
  // The plane the plane widget shows (the normal need not be unit length).
  void setPlane(const Eigen::Vector3d& point, const Eigen::Vector3d& normal);
  // The bones cut by the plane set last; the side the normal points to moves when
  // `movingAbove`, and is drawn with `moved` applied (x -> moved * x). Cuts again only
  // when the bones or the plane changed.
  void showCut(bool movingAbove, const Eigen::Isometry3d& moved);
  // The bones whole, in bone colour, with `why` under the view (no cut to show).
  void showUncut(const QString& why);
  // A line under the view (a bone that could not be read); empty hides it.
  void setNote(const QString& note);
  void clear();  // nothing to show (no model)

  DragMode dragMode() const { return mode_; }
  void setDragMode(DragMode mode);

  // For tests. The moving fragment's actor matrix (16 numbers, row by row), empty when
  // no fragment moves; the polygons of each fragment drawn (0: none).
  Q_INVOKABLE QVariantList movingMatrix() const;
  Q_INVOKABLE int fragmentPolygons(bool moving) const;
  // The plane widget's plane: origin (3) then unit normal (3), in metres.
  Q_INVOKABLE QVariantList widgetPlane() const;
  // The fragment box's transform from where it was placed (16 numbers, row by row).
  Q_INVOKABLE QVariantList widgetTransform() const;
  // A drag as the widgets make it, without the mouse: the representation set, then the
  // widget's start, interaction and end events. False when that widget is not the one
  // being dragged (see setDragMode) or shows nothing.
  Q_INVOKABLE bool dragPlane(const QVariantList& origin, const QVariantList& normal);
  Q_INVOKABLE bool dragFragment(const QVariantList& matrix);
  // Where a point of the segment frame (metres) is drawn, in the coordinates of the VTK
  // widget (the child named "osteotomyVtk", which takes the mouse).
  Q_INVOKABLE QPointF screenPosition(const QVariantList& point) const;
  Q_INVOKABLE QImage grabFrame();

 signals:
  // Each step of a drag of the plane widget (unit normal), and of the fragment box
  // (the transform of the moving fragment, from where it is cut off to where it goes).
  void planeDragged(const Eigen::Vector3d& point, const Eigen::Vector3d& normal);
  void fragmentDragged(const Eigen::Isometry3d& moved);

 private:
  // The constructor's parts.
  QLayout* buildDragModeBar();
  QWidget* buildView();
  void addBoneActors();
  void setUpPlaneWidget();  // the cutting plane (vtkImplicitPlaneWidget2)
  void setUpBoxWidget();    // the moving fragment's box, rigid motions only

  void recut();
  void placeBox();
  void updateWidgets();  // enables the widget of the mode when it has something to hold
  void fitCamera();
  void render();
  Eigen::Isometry3d boxTransform() const;  // the box now, from its placed corners
  void onPlaneInteraction(vtkObject*, unsigned long, void*);
  void onBoxInteraction(vtkObject*, unsigned long, void*);
  void onBoxStart(vtkObject*, unsigned long, void*);
  void onBoxEnd(vtkObject*, unsigned long, void*);
  void onPlaneStart(vtkObject*, unsigned long, void*);
  void onPlaneEnd(vtkObject*, unsigned long, void*);

  QVTKOpenGLNativeWidget* view_;
  QToolButton* planeButton_;
  QToolButton* fragmentButton_;
  QLabel* note_;
  QLabel* status_;
  vtkNew<vtkGenericOpenGLRenderWindow> window_;
  vtkNew<vtkRenderer> renderer_;
  vtkNew<vtkActor> fixedActor_;   // the bones whole, or the fragment that stays
  vtkNew<vtkActor> movingActor_;  // the fragment that moves, where it goes
  vtkNew<vtkImplicitPlaneWidget2> planeWidget_;
  vtkNew<vtkImplicitPlaneRepresentation> planeRepresentation_;
  vtkNew<vtkBoxWidget2> boxWidget_;
  vtkNew<vtkBoxRepresentation> boxRepresentation_;

  std::vector<BoneMesh> bones_;
  double bounds_[6] = {0, 0, 0, 0, 0, 0};  // of the bones (or a small box when none)
  Eigen::Vector3d point_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal_ = Eigen::Vector3d::UnitY();
  bool havePlane_ = false;
  // The cut of bones_ by the plane it was made with (recut when either changes).
  bool cutValid_ = false;
  Eigen::Vector3d cutPoint_, cutNormal_;
  std::vector<BoneMesh> below_, above_;
  int belowPolygons_ = 0, abovePolygons_ = 0;
  // What is shown.
  bool showingCut_ = false;
  bool movingAbove_ = true;
  Eigen::Isometry3d moved_ = Eigen::Isometry3d::Identity();
  // The fragment box's corners when placed (before any transform), to read its drags.
  std::array<Eigen::Vector3d, 8> placedCorners_;
  bool boxPlaced_ = false;
  bool draggingPlane_ = false;  // the setters leave a widget in the user's hand alone
  bool draggingBox_ = false;
  DragMode mode_ = DragMode::Plane;
  bool cameraFitted_ = false;
};

}  // namespace reconsim::osteotomy
