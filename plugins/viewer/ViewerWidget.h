// The viewer's window: the VTK scene of the session's model in a
// QVTKOpenGLNativeWidget (rotate with the left button, pan with the middle or
// shift-left, zoom with the wheel or right button), a tool bar (camera preset,
// shaded or wireframe, color mode, muscle groups, wrap surfaces per segment,
// screenshot) and the
// coordinate sliders. A click without a drag picks the nearest muscle or path
// point on the screen and makes it the session's selection. A selected path point
// carries a handle (a 3D cursor): dragging it previews the muscle's new path, and
// letting go applies one MovePathPoint, the position in the point's segment frame.
#pragma once

#include <vtkNew.h>

#include <Eigen/Core>
#include <QImage>
#include <QPoint>
#include <QSet>
#include <QTimer>
#include <QWidget>
#include <map>
#include <memory>

#include "reconsim/render/Render.h"

class QComboBox;
class QCheckBox;
class QMenu;
class QToolBar;
class QToolButton;
class QVTKOpenGLNativeWidget;
class vtkGenericOpenGLRenderWindow;
class vtkHandleWidget;
class vtkObject;
class vtkPointHandleRepresentation3D;
class vtkRenderer;

namespace reconsim::render {
class ModelScene;
}
namespace reconsim::sdk {
class ModelSession;
struct ModelChange;
}  // namespace reconsim::sdk

namespace reconsim::viewer {

class CoordinatePanel;

class ViewerWidget : public QWidget {
  Q_OBJECT

 public:
  explicit ViewerWidget(sdk::ModelSession* session, QWidget* parent = nullptr);
  ~ViewerWidget() override;

  CoordinatePanel* coordinates() const { return coordinates_; }
  QVTKOpenGLNativeWidget* view() const { return view_; }
  // Whether a model is drawn (false with every document closed: the view is blank).
  Q_INVOKABLE bool showsModel() const;
  // What the view shows now (rendered afresh).
  Q_INVOKABLE QImage grabFrame();
  bool saveScreenshot(const QString& png);
  // Where muscle `m`'s path point `k` is drawn, in the view's widget coordinates
  // (for picking and tests); false when it is not on screen.
  bool pointOnScreen(int muscle, int point, QPointF* where) const;
  // The same for callers that know the widget only by its meta-object (tests);
  // (-1, -1) when not on screen.
  Q_INVOKABLE QPointF screenPosition(int muscle, int point) const;
  // Picks what is drawn nearest to `position` (widget coordinates), within a few
  // pixels, and makes it the selection; false when nothing is near.
  bool pickAt(const QPoint& position);
  void setGroupVisible(const QString& group, bool visible);
  // The wrap surfaces: all of them, and those of one segment (by name); a segment's
  // stay hidden while it is hidden, whatever the first says.
  Q_INVOKABLE void setWrapsVisible(bool visible);
  Q_INVOKABLE void setSegmentWrapsVisible(const QString& segment, bool visible);
  // How many wrap surfaces are drawn now (for tests).
  Q_INVOKABLE int shownWrapCount() const;
  // Whether the path point handle is shown (a path point is selected), and where
  // its centre is drawn in widget coordinates ((-1, -1) when it is not shown).
  Q_INVOKABLE bool handleShown() const;
  Q_INVOKABLE QPointF handleScreenPosition() const;

 signals:
  void frameRendered();

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  // The constructor's parts, top to bottom.
  QToolBar* buildToolBar();
  QWidget* buildView(QWidget* splitter);
  void setUpPointHandle();  // the 3D cursor that drags the selected path point
  void connectControls();   // the view's first frame and the tool bar's controls
  void connectSession();

  void onModelChanged(const sdk::ModelChange& change);
  void rebuildScene();
  void showEmpty(bool empty);  // the blank renderer in the window, or not
  void refresh();  // scene update and render for the session's pose
  void applySelection();
  void applyVisibility();
  void render();
  void rebuildGroupMenu();
  void rebuildWrapMenu();  // one entry per segment that holds wraps
  void applyWrapOptions();  // the shown wraps into options_, for the current model
  // Where a root-frame point is drawn, in widget coordinates; false off screen.
  bool worldOnScreen(const Eigen::Vector3d& x, QPointF* where) const;
  void stepHeldKeys();
  bool handleKey(QKeyEvent* event, bool pressed);
  // The handle on the selected path point (placed for the session's pose).
  void placeHandle();
  // The handle's position as the selected point's position in its segment frame.
  Eigen::Vector3d handleInSegment() const;
  bool handleOnExistingPoint() const;
  void onHandleStart(vtkObject*, unsigned long, void*);
  void onHandleMoved(vtkObject*, unsigned long, void*);
  void onHandleReleased(vtkObject*, unsigned long, void*);

  sdk::ModelSession* session_;
  QVTKOpenGLNativeWidget* view_;
  vtkNew<vtkGenericOpenGLRenderWindow> window_;
  std::unique_ptr<render::ModelScene> scene_;
  vtkNew<vtkRenderer> empty_;  // drawn when there is no model
  render::RenderOptions options_;
  CoordinatePanel* coordinates_;
  QComboBox* viewBox_;
  QComboBox* colorBox_;
  QCheckBox* wireframeBox_;
  QMenu* groupMenu_;
  QSet<QString> hiddenGroups_;
  QToolButton* wrapButton_;
  QMenu* wrapMenu_;
  bool wrapsShown_ = true;
  QSet<QString> hiddenWrapSegments_;
  QPoint pressPosition_;
  bool viewFitted_ = false;
  // Keys held down: coordinate -> direction (+1, -1); stepped by a timer.
  std::map<int, int> held_;
  QTimer keyTimer_;
  vtkNew<vtkPointHandleRepresentation3D> handleRepresentation_;
  vtkNew<vtkHandleWidget> handle_;
  int handleMuscle_ = -1;  // the path point the handle is on (-1: hidden)
  int handlePoint_ = -1;
  bool handleDragging_ = false;
};

}  // namespace reconsim::viewer
