#include "gui/widgets/ModelBrowser.h"

#include <QHeaderView>

#include "gui/logic/DocumentSession.h"
#include "reconsim/model/Units.h"

namespace reconsim::gui {

namespace {
constexpr int kMuscleRole = Qt::UserRole + 1;

QString rangeText(const Coordinate& c) {
  if (c.kind == CoordinateKind::Rotational) {
    return QStringLiteral("%1 to %2 deg")
        .arg(radians_to_degrees(c.range_min), 0, 'g', 4)
        .arg(radians_to_degrees(c.range_max), 0, 'g', 4);
  }
  return QStringLiteral("%1 to %2 m").arg(c.range_min, 0, 'g', 4).arg(c.range_max, 0, 'g', 4);
}
}  // namespace

ModelBrowser::ModelBrowser(DocumentSession* document, QWidget* parent)
    : QTreeWidget(parent), document_(document) {
  setColumnCount(2);
  setHeaderLabels({tr("Name"), tr("Details")});
  header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  rebuild();
  connect(document_, &sdk::ModelSession::modelChanged, this, [this] { rebuild(); });
  connect(document_, &sdk::ModelSession::selectionChanged, this, [this] { showSelection(); });
  connect(this, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem* item) {
    if (updating_ || !item) return;
    const QVariant muscle = item->data(0, kMuscleRole);
    if (muscle.isValid()) document_->setSelection(muscle.toInt());
  });
}

void ModelBrowser::rebuild() {
  updating_ = true;
  clear();
  const Model& m = document_->model();
  auto* segments = new QTreeWidgetItem(this, {tr("Segments"), QString::number(m.segments.size())});
  for (const Segment& s : m.segments)
    new QTreeWidgetItem(segments, {QString::fromStdString(s.name)});
  auto* joints = new QTreeWidgetItem(this, {tr("Joints"), QString::number(m.joints.size())});
  for (const Joint& j : m.joints) {
    new QTreeWidgetItem(joints, {QString::fromStdString(j.name),
                                 QStringLiteral("%1 -> %2")
                                     .arg(QString::fromStdString(m.segments[j.parent].name),
                                          QString::fromStdString(m.segments[j.child].name))});
  }
  auto* coordinates =
      new QTreeWidgetItem(this, {tr("Coordinates"), QString::number(m.coordinates.size())});
  for (const Coordinate& c : m.coordinates) {
    new QTreeWidgetItem(coordinates, {QString::fromStdString(c.name), rangeText(c)});
  }
  auto* muscles = new QTreeWidgetItem(this, {tr("Muscles"), QString::number(m.muscles.size())});
  for (const MuscleGroup& g : m.groups) {
    auto* group = new QTreeWidgetItem(
        muscles, {QString::fromStdString(g.name), QString::number(g.muscles.size())});
    for (int i : g.muscles) {
      auto* item = new QTreeWidgetItem(group, {QString::fromStdString(m.muscles[i].name)});
      item->setData(0, kMuscleRole, i);
    }
  }
  muscles->setExpanded(true);
  updating_ = false;
  showSelection();
}

void ModelBrowser::showSelection() {
  const int muscle = document_->selectedMuscle();
  updating_ = true;
  QTreeWidgetItemIterator it(this);
  for (; *it; ++it) {
    const QVariant v = (*it)->data(0, kMuscleRole);
    if (v.isValid() && v.toInt() == muscle) {
      setCurrentItem(*it);
      scrollToItem(*it);
      break;
    }
  }
  updating_ = false;
}

}  // namespace reconsim::gui
