#include "SplineView.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace reconsim::joint_editor {

namespace {
constexpr double kMargin = 0.08;     // of the knots' span, around them
constexpr double kGrabRadius = 7.0;  // pixels
constexpr double kDragSlop = 2.0;    // pixels a press may move and stay a click
constexpr int kCurveSamples = 240;
constexpr int kLeft = 56, kRight = 12, kTop = 12, kBottom = 34;  // pixels around the plot
}  // namespace

SplineView::SplineView(QWidget* parent)
    : QWidget(parent), marker_(std::numeric_limits<double>::quiet_NaN()) {
  setObjectName(QStringLiteral("splineView"));
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(false);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void SplineView::setFunction(const ScalarFunction& function, double xScale, double yScale,
                             const QString& xLabel, const QString& yLabel) {
  const bool sameShape = function_ && function_->size() == function.size();
  function_ = function;
  xScale_ = xScale;
  yScale_ = yScale;
  xLabel_ = xLabel;
  yLabel_ = yLabel;
  dragging_ = false;
  if (!sameShape || selected_ >= static_cast<int>(function.size())) selected_ = -1;
  fitRange();
  update();
}

void SplineView::clearFunction() {
  function_.reset();
  dragging_ = false;
  selected_ = -1;
  update();
}

void SplineView::setMarker(double x) {
  marker_ = x;
  update();
}

void SplineView::selectPoint(int index) {
  if (!function_ || index < -1 || index >= static_cast<int>(function_->size())) index = -1;
  if (index == selected_) return;
  selected_ = index;
  update();
  emit selectedPointChanged(selected_);
}

int SplineView::pointCount() const {
  return function_ ? static_cast<int>(function_->size()) : 0;
}

void SplineView::fitRange() {
  if (!function_) return;
  const auto& x = function_->x();
  const auto& y = function_->y();
  const auto [xLow, xHigh] = std::minmax_element(x.begin(), x.end());
  const auto [yLow, yHigh] = std::minmax_element(y.begin(), y.end());
  double x0 = *xLow * xScale_, x1 = *xHigh * xScale_;
  double y0 = *yLow * yScale_, y1 = *yHigh * yScale_;
  if (x0 > x1) std::swap(x0, x1);
  if (y0 > y1) std::swap(y0, y1);
  // A flat function still gets a band to drag in: one display unit (1 mm, 1 degree).
  const double xSpan = std::max(x1 - x0, 1e-9);
  const double ySpan = std::max(y1 - y0, 1.0);
  xMin_ = x0 - kMargin * xSpan;
  xMax_ = x1 + kMargin * xSpan;
  const double yMid = 0.5 * (y0 + y1);
  yMin_ = std::min(y0, yMid - 0.5 * ySpan) - kMargin * ySpan;
  yMax_ = std::max(y1, yMid + 0.5 * ySpan) + kMargin * ySpan;
}

QRectF SplineView::plotRect() const {
  return QRectF(kLeft, kTop, std::max(10, width() - kLeft - kRight),
                std::max(10, height() - kTop - kBottom));
}

QPointF SplineView::toPixel(double x, double y) const {
  const QRectF r = plotRect();
  const double u = (x * xScale_ - xMin_) / (xMax_ - xMin_);
  const double v = (y * yScale_ - yMin_) / (yMax_ - yMin_);
  return {r.left() + u * r.width(), r.bottom() - v * r.height()};
}

QPointF SplineView::toFunction(const QPointF& pixel) const {
  const QRectF r = plotRect();
  const double u = (pixel.x() - r.left()) / r.width();
  const double v = (r.bottom() - pixel.y()) / r.height();
  return {(xMin_ + u * (xMax_ - xMin_)) / xScale_, (yMin_ + v * (yMax_ - yMin_)) / yScale_};
}

QPointF SplineView::pointPosition(int index) const {
  if (!function_ || index < 0 || index >= static_cast<int>(function_->size())) {
    return {-1, -1};
  }
  return toPixel(function_->x()[index], function_->y()[index]);
}

int SplineView::knotNear(const QPointF& pixel) const {
  int best = -1;
  double bestDistance = kGrabRadius;
  for (int i = 0; i < pointCount(); ++i) {
    const QPointF d = pointPosition(i) - pixel;
    const double distance = std::hypot(d.x(), d.y());
    if (distance <= bestDistance) {
      bestDistance = distance;
      best = i;
    }
  }
  return best;
}

std::optional<ScalarFunction> SplineView::previewFunction() const {
  if (!function_) return std::nullopt;
  if (!dragging_ || !dragMoved_) return function_;
  std::vector<double> x = function_->x();
  std::vector<double> y = function_->y();
  x[selected_] = dragValue_.x();
  y[selected_] = dragValue_.y();
  try {
    return ScalarFunction(function_->kind(), x, y);
  } catch (const std::exception&) {
    return std::nullopt;  // x no longer increasing: drawn as a warning
  }
}

void SplineView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), palette().base());
  const QRectF r = plotRect();
  p.setPen(palette().mid().color());
  p.drawRect(r);
  if (!function_) {
    p.setPen(palette().text().color());
    p.drawText(r, Qt::AlignCenter, tr("A dof that is a function of a coordinate shows here"));
    return;
  }
  // Axis labels and the range's ends.
  p.setPen(palette().text().color());
  const QFontMetrics fm = p.fontMetrics();
  p.drawText(QRectF(r.left(), r.bottom() + 2, r.width(), fm.height()), Qt::AlignLeft,
             QString::number(xMin_, 'g', 4));
  p.drawText(QRectF(r.left(), r.bottom() + 2, r.width(), fm.height()), Qt::AlignRight,
             QString::number(xMax_, 'g', 4));
  p.drawText(QRectF(r.left(), r.bottom() + 2 + fm.height(), r.width(), fm.height()),
             Qt::AlignHCenter, xLabel_);
  p.drawText(QRectF(0, r.top(), kLeft - 4, fm.height()), Qt::AlignRight,
             QString::number(yMax_, 'g', 4));
  p.drawText(QRectF(0, r.bottom() - fm.height(), kLeft - 4, fm.height()), Qt::AlignRight,
             QString::number(yMin_, 'g', 4));
  p.save();
  p.translate(12, r.center().y());
  p.rotate(-90);
  p.drawText(QRectF(-r.height() / 2, -fm.height() / 2, r.height(), fm.height()), Qt::AlignCenter,
             yLabel_);
  p.restore();

  p.setClipRect(r);
  const std::optional<ScalarFunction> shown = previewFunction();
  if (shown) {
    QPainterPath path;
    for (int i = 0; i <= kCurveSamples; ++i) {
      const double x = (xMin_ + (xMax_ - xMin_) * i / kCurveSamples) / xScale_;
      const QPointF pixel = toPixel(x, shown->value(x));
      if (i == 0) {
        path.moveTo(pixel);
      } else {
        path.lineTo(pixel);
      }
    }
    p.setPen(QPen(dragging_ && dragMoved_ ? QColor(90, 140, 220) : QColor(30, 80, 200), 2));
    p.drawPath(path);
  }
  // The knots (during a drag the dragged one where the mouse is).
  for (int i = 0; i < pointCount(); ++i) {
    QPointF pixel = pointPosition(i);
    if (dragging_ && dragMoved_ && i == selected_) pixel = toPixel(dragValue_.x(), dragValue_.y());
    const bool bad = dragging_ && dragMoved_ && i == selected_ && !shown;
    p.setPen(QPen(Qt::black, 1));
    p.setBrush(bad ? QColor(220, 40, 40) : (i == selected_ ? QColor(250, 200, 40) : Qt::white));
    p.drawEllipse(pixel, 4.5, 4.5);
  }
  // The current coordinate value on the curve.
  if (std::isfinite(marker_) && shown) {
    const QPointF at = toPixel(marker_, shown->value(marker_));
    p.setPen(QPen(QColor(200, 40, 40), 1, Qt::DashLine));
    p.drawLine(QPointF(at.x(), r.top()), QPointF(at.x(), r.bottom()));
    p.setPen(QPen(QColor(200, 40, 40), 2));
    p.setBrush(QColor(200, 40, 40));
    p.drawEllipse(at, 3.5, 3.5);
  }
}

void SplineView::mousePressEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton || !function_) return QWidget::mousePressEvent(event);
  setFocus(Qt::MouseFocusReason);
  const int knot = knotNear(event->localPos());
  selectPoint(knot);
  dragging_ = knot >= 0;
  dragMoved_ = false;
  pressPixel_ = event->localPos();
  if (dragging_) dragValue_ = QPointF(function_->x()[knot], function_->y()[knot]);
  event->accept();
}

void SplineView::mouseMoveEvent(QMouseEvent* event) {
  // The drag is this view's own state, not event->buttons(): a test's synthetic
  // moves may not carry the button.
  if (!dragging_) return QWidget::mouseMoveEvent(event);
  const QPointF d = event->localPos() - pressPixel_;
  if (!dragMoved_ && std::hypot(d.x(), d.y()) < kDragSlop) return;
  dragMoved_ = true;
  dragValue_ = toFunction(event->localPos());
  update();
  event->accept();
}

void SplineView::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton || !dragging_) return QWidget::mouseReleaseEvent(event);
  if (dragMoved_ || std::hypot(event->localPos().x() - pressPixel_.x(),
                               event->localPos().y() - pressPixel_.y()) >= kDragSlop) {
    dragValue_ = toFunction(event->localPos());
    dragMoved_ = true;
  }
  const bool moved = dragMoved_;
  const int index = selected_;
  const QPointF value = dragValue_;
  dragging_ = false;
  dragMoved_ = false;
  update();
  // The owner may replace the function (setFunction) from this signal.
  if (moved) emit pointMoved(index, value.x(), value.y());
  event->accept();
}

void SplineView::mouseDoubleClickEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton || !function_) return;
  if (knotNear(event->localPos()) >= 0) return;  // on a knot: a press, not an addition
  if (!plotRect().contains(event->localPos())) return;
  dragging_ = false;
  const QPointF value = toFunction(event->localPos());
  emit pointAdded(value.x(), value.y());
  event->accept();
}

void SplineView::keyPressEvent(QKeyEvent* event) {
  if ((event->key() == Qt::Key_Delete || event->key() == Qt::Key_Backspace) && selected_ >= 0) {
    emit pointDeleteRequested(selected_);
    event->accept();
    return;
  }
  QWidget::keyPressEvent(event);
}

}  // namespace reconsim::joint_editor
