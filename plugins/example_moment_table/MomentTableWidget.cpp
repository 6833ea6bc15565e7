#include "MomentTableWidget.h"

#include <reconsim/model/Evaluation.h>
#include <reconsim/sdk/ModelSession.h>

#include <QComboBox>
#include <QHeaderView>
#include <QTableWidget>
#include <QVBoxLayout>

namespace moment_table {

MomentTableWidget::MomentTableWidget(reconsim::sdk::ModelSession* session, QWidget* parent)
    : QWidget(parent), session_(session) {
  setObjectName(QStringLiteral("momentTable"));
  auto* layout = new QVBoxLayout(this);
  coordinateBox_ = new QComboBox(this);
  coordinateBox_->setObjectName(QStringLiteral("coordinate"));
  layout->addWidget(coordinateBox_);
  table_ = new QTableWidget(0, 3, this);
  table_->setHorizontalHeaderLabels({tr("Muscle"), tr("Moment arm (cm)"), tr("Moment (N m)")});
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  layout->addWidget(table_);

  connect(coordinateBox_, qOverload<int>(&QComboBox::currentIndexChanged), this,
          [this] { refresh(); });
  connect(session_, &reconsim::sdk::ModelSession::modelChanged, this, [this](const auto& change) {
    using Kind = reconsim::sdk::ModelChange::Kind;
    if (change.kind == Kind::Everything || change.kind == Kind::MuscleList) {
      rebuild();
    } else {
      refresh();
    }
  });
  connect(session_, &reconsim::sdk::ModelSession::poseChanged, this, [this] { refresh(); });
  connect(session_, &reconsim::sdk::ModelSession::modelClosed, this, [this] { rebuild(); });
  connect(table_, &QTableWidget::currentCellChanged, this, [this](int row) {
    if (session_->hasModel() && row >= 0 && row != session_->selectedMuscle()) {
      session_->setSelection(row);
    }
  });
  connect(session_, &reconsim::sdk::ModelSession::selectionChanged, this, [this] {
    const int m = session_->hasModel() ? session_->selectedMuscle() : -1;
    if (m >= 0 && m < table_->rowCount() && table_->currentRow() != m) table_->selectRow(m);
  });
  rebuild();
}

void MomentTableWidget::rebuild() {
  const QString previous = coordinateBox_->currentText();
  QSignalBlocker block(coordinateBox_);
  coordinateBox_->clear();
  table_->setRowCount(0);
  if (!session_->hasModel()) return;
  const reconsim::Model& model = session_->model();
  for (const reconsim::Coordinate& c : model.coordinates) {
    coordinateBox_->addItem(QString::fromStdString(c.name));
  }
  const int keep = coordinateBox_->findText(previous);
  const int knee = coordinateBox_->findText(QStringLiteral("knee_angle"));
  coordinateBox_->setCurrentIndex(keep >= 0 ? keep : (knee >= 0 ? knee : 0));
  table_->setRowCount(static_cast<int>(model.muscles.size()));
  for (int m = 0; m < static_cast<int>(model.muscles.size()); ++m) {
    table_->setItem(m, 0, new QTableWidgetItem(QString::fromStdString(model.muscles[m].name)));
    table_->setItem(m, 1, new QTableWidgetItem);
    table_->setItem(m, 2, new QTableWidgetItem);
  }
  refresh();
}

void MomentTableWidget::refresh() {
  if (!session_->hasModel()) return;
  const int c = coordinateBox_->currentIndex();
  const reconsim::State& state = session_->state();
  if (c < 0 || static_cast<std::size_t>(c) >= state.q.size()) return;
  const int rows = std::min<int>(table_->rowCount(), static_cast<int>(state.muscles.size()));
  for (int m = 0; m < rows; ++m) {
    // r = -dL/dq in metres; shown in centimetres, as the dissertation's plots are.
    table_->item(m, 1)->setText(QString::number(state.moment_arm(m, c) * 100.0, 'f', 2));
    table_->item(m, 2)->setText(QString::number(reconsim::muscle_moment(state, m, c), 'f', 1));
  }
}

}  // namespace moment_table
