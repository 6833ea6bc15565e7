#include "PlotChartView.h"

#include <QVTKOpenGLNativeWidget.h>
#include <vtkAxis.h>
#include <vtkChartXY.h>
#include <vtkContextInteractorStyle.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include <QMouseEvent>
#include <QVBoxLayout>
#include <algorithm>

namespace reconsim::plot_maker {

namespace {
constexpr int kClickSlop = 3;  // pixels a click may move and stay a click (not a pan)
}

PlotChartView::PlotChartView(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  view_ = new QVTKOpenGLNativeWidget(this);
  view_->setObjectName(QStringLiteral("chart"));
  window_->SetMultiSamples(0);  // as the viewer: Mesa's llvmpipe shows black otherwise
  // The widget gives the window its Qt interactor; the chart's renderer then
  // moves into the window, and the interactor sends its events to the chart's scene.
  view_->setRenderWindow(window_);
  vtkRenderWindowInteractor* interactor = view_->interactor();
  chart_.view()->SetRenderWindow(window_);
  chart_.view()->SetInteractor(interactor);
  vtkNew<vtkContextInteractorStyle> style;
  style->SetScene(chart_.view()->GetScene());
  interactor->SetInteractorStyle(style);
  view_->setMinimumSize(240, 160);
  view_->setMouseTracking(true);
  view_->installEventFilter(this);
  layout->addWidget(view_);
}

PlotChartView::~PlotChartView() {
  // The widget (a child, deleted after the chart) must not draw the chart's renderer.
  window_->RemoveRenderer(chart_.view()->GetRenderer());
}

void PlotChartView::render() {
  window_->Render();
  view_->update();
}

std::optional<PlotChartView::PlotArea> PlotChartView::plotArea() const {
  vtkChartXY* chart = const_cast<render::PlotChart&>(chart_).chart();
  if (!chart) return std::nullopt;
  vtkAxis* bottom = chart->GetAxis(vtkAxis::BOTTOM);
  vtkAxis* left = chart->GetAxis(vtkAxis::LEFT);
  if (!bottom || !left) return std::nullopt;
  // The axes' end points are placed when the chart is laid out for drawing.
  const float* b1 = bottom->GetPoint1();
  const float* b2 = bottom->GetPoint2();
  const float* l2 = left->GetPoint2();
  PlotArea area{b1[0], b2[0], b1[1], l2[1], bottom->GetMinimum(), bottom->GetMaximum()};
  if (!(area.right > area.left) || !(area.top > area.bottom) || !(area.xMax > area.xMin)) {
    return std::nullopt;
  }
  return area;
}

std::optional<double> PlotChartView::xAt(const QPoint& position) const {
  const std::optional<PlotArea> area = plotArea();
  if (!area) return std::nullopt;
  const double ratio = view_->devicePixelRatioF();
  const double sx = position.x() * ratio;
  const double sy = (view_->height() - position.y()) * ratio;
  if (sx < area->left || sx > area->right || sy < area->bottom || sy > area->top) {
    return std::nullopt;
  }
  return area->xMin + (sx - area->left) / (area->right - area->left) * (area->xMax - area->xMin);
}

std::optional<QPointF> PlotChartView::positionOf(double x) const {
  const std::optional<PlotArea> area = plotArea();
  if (!area || x < area->xMin || x > area->xMax) return std::nullopt;
  const double ratio = view_->devicePixelRatioF();
  const double sx =
      area->left + (x - area->xMin) / (area->xMax - area->xMin) * (area->right - area->left);
  const double sy = (area->bottom + area->top) / 2;
  return QPointF(sx / ratio, view_->height() - sy / ratio);
}

bool PlotChartView::eventFilter(QObject* watched, QEvent* event) {
  if (watched == view_) {
    switch (event->type()) {
      case QEvent::MouseMove: {
        const auto* e = static_cast<QMouseEvent*>(event);
        if (const std::optional<double> x = xAt(e->pos())) {
          emit hovered(*x);
        } else {
          emit left();
        }
        break;
      }
      case QEvent::Leave:
        emit left();
        break;
      case QEvent::MouseButtonPress: {
        const auto* e = static_cast<QMouseEvent*>(event);
        if (e->button() == Qt::LeftButton) pressPosition_ = e->pos();
        break;
      }
      case QEvent::MouseButtonRelease: {
        const auto* e = static_cast<QMouseEvent*>(event);
        if (e->button() == Qt::LeftButton &&
            (e->pos() - pressPosition_).manhattanLength() <= kClickSlop) {
          if (const std::optional<double> x = xAt(e->pos())) emit clicked(*x);
        }
        break;
      }
      case QEvent::Resize: {
        // The best corner for the legend depends on the chart's shape: place it
        // again for the new size (device pixels, as VTK draws).
        const qreal ratio = view_->devicePixelRatioF();
        chart_.fit_legend(static_cast<int>(view_->width() * ratio),
                          static_cast<int>(view_->height() * ratio));
        break;
      }
      case QEvent::KeyPress:
      case QEvent::KeyRelease:
        // VTK's keys (e, q: end the program; w, s: wire frame) mean nothing here.
        return true;
      default:
        break;
    }
  }
  return QWidget::eventFilter(watched, event);
}

}  // namespace reconsim::plot_maker
