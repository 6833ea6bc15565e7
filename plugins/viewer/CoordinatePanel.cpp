#include "CoordinatePanel.h"

#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>
#include <QSlider>
#include <cmath>

#include "reconsim/model/Units.h"
#include "reconsim/sdk/ModelSession.h"

namespace reconsim::viewer {

namespace {
constexpr int kSliderStepsPerUnit = 10;  // tenths of a degree (or millimetre)
}

CoordinatePanel::CoordinatePanel(sdk::ModelSession* session, QWidget* parent)
    : QWidget(parent), session_(session) {
  new QGridLayout(this);
  rebuild();
}

QSlider* CoordinatePanel::slider(int coordinate) const {
  return coordinate >= 0 && coordinate < static_cast<int>(rows_.size()) ? rows_[coordinate].slider
                                                                        : nullptr;
}

QDoubleSpinBox* CoordinatePanel::spinBox(int coordinate) const {
  return coordinate >= 0 && coordinate < static_cast<int>(rows_.size()) ? rows_[coordinate].spin
                                                                        : nullptr;
}

void CoordinatePanel::rebuild() {
  auto* grid = static_cast<QGridLayout*>(layout());
  while (QLayoutItem* item = grid->takeAt(0)) {
    delete item->widget();
    delete item;
  }
  rows_.clear();
  if (!session_->hasModel()) return;
  const Model& model = session_->model();
  for (int c = 0; c < static_cast<int>(model.coordinates.size()); ++c) {
    const Coordinate& coordinate = model.coordinates[c];
    Row row;
    const bool rotational = coordinate.kind == CoordinateKind::Rotational;
    row.scale = rotational ? kDegreesPerRadian : kMillimetresPerMetre;
    double lo = coordinate.range_min * row.scale, hi = coordinate.range_max * row.scale;
    if (!(hi > lo)) {
      lo = rotational ? -180.0 : -100.0;
      hi = -lo;
    }
    row.slider = new QSlider(Qt::Horizontal, this);
    row.slider->setObjectName(QString::fromStdString("slider." + coordinate.name));
    row.slider->setRange(static_cast<int>(std::ceil(lo * kSliderStepsPerUnit)),
                         static_cast<int>(std::floor(hi * kSliderStepsPerUnit)));
    row.slider->setEnabled(!coordinate.locked);
    row.spin = new QDoubleSpinBox(this);
    row.spin->setObjectName(QString::fromStdString("spin." + coordinate.name));
    row.spin->setRange(lo, hi);
    row.spin->setDecimals(1);
    row.spin->setSuffix(rotational ? QStringLiteral(" deg") : QStringLiteral(" mm"));
    row.spin->setKeyboardTracking(false);
    row.spin->setEnabled(!coordinate.locked);
    auto* label = new QLabel(QString::fromStdString(coordinate.name), this);
    grid->addWidget(label, c, 0);
    grid->addWidget(row.slider, c, 1);
    grid->addWidget(row.spin, c, 2);
    const double scale = row.scale;
    connect(row.slider, &QSlider::valueChanged, this, [this, c, scale](int v) {
      if (updating_) return;
      session_->setCoordinate(c, v / (kSliderStepsPerUnit * scale));
      // A click on the track or a key moves without a drag: that is a whole edit.
      if (!rows_[c].slider->isSliderDown()) commit(c);
    });
    connect(row.slider, &QSlider::sliderReleased, this, [this, c] { commit(c); });
    connect(row.spin, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
            [this, c, scale](double v) {
              if (updating_) return;
              session_->setCoordinate(c, v / scale);
              commit(c);
            });
    rows_.push_back(row);
  }
  grid->setColumnStretch(1, 1);
  showPose();
}

void CoordinatePanel::showPose() {
  if (!session_->hasModel()) return;
  const State& state = session_->state();
  updating_ = true;
  for (std::size_t c = 0; c < rows_.size() && c < state.q.size(); ++c) {
    const double v = state.q[c] * rows_[c].scale;
    if (!rows_[c].slider->isSliderDown()) {
      rows_[c].slider->setValue(static_cast<int>(std::lround(v * kSliderStepsPerUnit)));
    }
    rows_[c].spin->setValue(v);
  }
  updating_ = false;
}

void CoordinatePanel::commit(int coordinate) {
  if (!session_->hasModel()) return;
  const Model& model = session_->model();
  const double value = session_->state().q[coordinate];
  if (value == model.coordinates[coordinate].default_value) return;  // nothing to record
  QString error;
  if (!session_->apply(SetCoordinate{model.coordinates[coordinate].name, value}, &error)) {
    session_->reportProblem(QStringLiteral("viewer"), error);
  }
}

}  // namespace reconsim::viewer
