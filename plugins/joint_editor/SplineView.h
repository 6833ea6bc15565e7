// A kinematic function drawn as a curve with its knots (Figure 3.5 of the
// dissertation): a knot can be dragged (the curve follows as a preview; the edit
// is announced on release), a double-click on empty space adds a knot there, and
// Delete removes the selected knot. The view only announces edits; its owner
// turns them into operations and gives it the function back.
//
// Units: the function's knots are SI (radians, metres); the view shows them
// scaled into display units (degrees, millimetres) and announces SI values.
//
// Driving it from a test, by meta-object only: pointPosition(i) gives knot i's
// pixel in the widget; a left press there, QMouseEvent MouseMove events (with
// Qt::LeftButton held) and a release at the new pixel move the knot.
#pragma once

#include <QPointF>
#include <QRectF>
#include <QString>
#include <QWidget>
#include <optional>

#include "reconsim/model/ScalarFunction.h"

namespace reconsim::joint_editor {

class SplineView : public QWidget {
  Q_OBJECT

 public:
  explicit SplineView(QWidget* parent = nullptr);

  // Shows `function`; `xScale`, `yScale` turn SI into display units. The view's
  // range is fitted to the knots (kept while a knot is dragged).
  void setFunction(const ScalarFunction& function, double xScale, double yScale,
                   const QString& xLabel, const QString& yLabel);
  void clearFunction();
  bool hasFunction() const { return function_.has_value(); }

  // The current coordinate value (SI), drawn as a marker on the curve; NaN: none.
  void setMarker(double x);

  int selectedPoint() const { return selected_; }
  void selectPoint(int index);

  // Knot `index` in widget pixels ((-1, -1) when there is no such knot).
  Q_INVOKABLE QPointF pointPosition(int index) const;
  Q_INVOKABLE int pointCount() const;
  // A widget pixel as a function value pair (SI), and back.
  QPointF toFunction(const QPointF& pixel) const;
  QPointF toPixel(double x, double y) const;

 signals:
  // All in SI.
  void pointMoved(int index, double x, double y);
  void pointAdded(double x, double y);
  void pointDeleteRequested(int index);
  void selectedPointChanged(int index);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  QSize sizeHint() const override { return {360, 240}; }
  QSize minimumSizeHint() const override { return {200, 140}; }

 private:
  QRectF plotRect() const;
  void fitRange();
  int knotNear(const QPointF& pixel) const;
  // The knots with the dragged one moved (SI), and whether they make a function.
  std::optional<ScalarFunction> previewFunction() const;

  std::optional<ScalarFunction> function_;
  double xScale_ = 1.0;
  double yScale_ = 1.0;
  QString xLabel_;
  QString yLabel_;
  // The range shown, in display units.
  double xMin_ = 0.0, xMax_ = 1.0, yMin_ = 0.0, yMax_ = 1.0;
  double marker_;
  int selected_ = -1;
  bool dragging_ = false;
  bool dragMoved_ = false;
  QPointF pressPixel_;
  QPointF dragValue_;  // the dragged knot's SI value during a drag
};

}  // namespace reconsim::joint_editor
