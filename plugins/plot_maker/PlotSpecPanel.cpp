#include "PlotSpecPanel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QListWidget>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>

#include "reconsim/model/Units.h"

namespace reconsim::plot_maker {

namespace {
constexpr int kDefaultPoints = 100;
constexpr int kMostPointsInMenu = 5000;  // more is possible (kMaxPlotPoints) but not useful here

bool needsMomentCoordinate(Quantity q) {
  return q == Quantity::MomentArm || q == Quantity::Moment || q == Quantity::ActiveMoment;
}

// Combo boxes as wide as a short name, not their longest item: the panel sits in
// a narrow column beside the chart.
QComboBox* makeMenu(const QString& name, QWidget* parent) {
  auto* box = new QComboBox(parent);
  box->setObjectName(name);
  box->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  box->setMinimumContentsLength(10);
  return box;
}

QListWidget* makeChoiceList(const QString& name, QWidget* parent) {
  auto* list = new QListWidget(parent);
  list->setObjectName(name);
  list->setSelectionMode(QAbstractItemView::NoSelection);
  list->setMinimumHeight(90);
  return list;
}
}  // namespace

PlotSpecPanel::PlotSpecPanel(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("plotSpec"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  auto* form = new QFormLayout;
  layout->addLayout(form);

  quantityBox_ = makeMenu(QStringLiteral("quantity"), this);
  for (Quantity q : all_quantities()) {
    // Shown by its label, known by the name the command line and Lua use.
    quantityBox_->addItem(QString::fromStdString(quantity_label(q)), QString(to_string(q)));
  }
  quantityBox_->setCurrentIndex(quantityBox_->findData(QString(to_string(Quantity::Moment))));
  quantityBox_->setToolTip(tr("Lua and CLI: quantity (rs.plot{quantity = ...}, --quantity)"));
  form->addRow(tr("Plot"), quantityBox_);

  coordinateBox_ = makeMenu(QStringLiteral("coordinate"), this);
  coordinateBox_->setToolTip(
      tr("Lua and CLI: coordinate (rs.plot{coordinate = ...}, --coordinate)"));
  form->addRow(tr("versus"), coordinateBox_);

  auto makeRangeBox = [this](const QString& name) {
    auto* box = new QDoubleSpinBox(this);
    box->setObjectName(name);
    box->setKeyboardTracking(false);  // a plot per value entered, not per key
    return box;
  };
  fromBox_ = makeRangeBox(QStringLiteral("from"));
  toBox_ = makeRangeBox(QStringLiteral("to"));
  fromBox_->setToolTip(tr("Lua and CLI: from, in deg (m for a translation)"));
  toBox_->setToolTip(tr("Lua and CLI: to, in deg (m for a translation)"));
  form->addRow(tr("from"), fromBox_);
  form->addRow(tr("to"), toBox_);

  pointsBox_ = new QSpinBox(this);
  pointsBox_->setObjectName(QStringLiteral("points"));
  pointsBox_->setRange(2, kMostPointsInMenu);
  pointsBox_->setValue(kDefaultPoints);
  pointsBox_->setKeyboardTracking(false);
  pointsBox_->setToolTip(tr("Lua: points, the curve's sample points, both ends included"));
  form->addRow(tr("points"), pointsBox_);

  momentBox_ = makeMenu(QStringLiteral("momentCoordinate"), this);
  momentBox_->setToolTip(
      tr("The coordinate moment arms and moments are taken about (Lua and CLI: "
         "moment_coordinate, --moment-coordinate)"));
  form->addRow(tr("about"), momentBox_);

  layout->addWidget(new QLabel(tr("Muscles"), this));
  muscleList_ = makeChoiceList(QStringLiteral("muscles"), this);
  muscleList_->setToolTip(tr("Lua and CLI: muscles, one curve each"));
  layout->addWidget(muscleList_, 2);
  layout->addWidget(new QLabel(tr("Groups"), this));
  groupList_ = makeChoiceList(QStringLiteral("groups"), this);
  groupList_->setToolTip(tr("Lua: groups, one summed curve each"));
  layout->addWidget(groupList_, 1);
  membersBox_ = new QCheckBox(tr("Each member of a group"), this);
  membersBox_->setObjectName(QStringLiteral("groupMembers"));
  membersBox_->setToolTip(tr("Off: one curve per group, the sum of its members (Lua: members)"));
  layout->addWidget(membersBox_);

  auto changed = [this] {
    if (!filling_) emit specChanged();
  };
  connect(quantityBox_, qOverload<int>(&QComboBox::currentIndexChanged), this, [=] {
    updateMomentChoice();
    changed();
  });
  connect(coordinateBox_, qOverload<int>(&QComboBox::currentIndexChanged), this,
          [this] { onCoordinateChosen(); });
  connect(fromBox_, qOverload<double>(&QDoubleSpinBox::valueChanged), this, changed);
  connect(toBox_, qOverload<double>(&QDoubleSpinBox::valueChanged), this, changed);
  connect(pointsBox_, qOverload<int>(&QSpinBox::valueChanged), this, changed);
  connect(momentBox_, qOverload<int>(&QComboBox::currentIndexChanged), this, [=] {
    if (filling_) return;
    wantedMomentCoordinate_ = momentBox_->currentData().toString().toStdString();
    changed();
  });
  connect(muscleList_, &QListWidget::itemChanged, this,
          [this](QListWidgetItem* item) { onItemChanged(item, &wantedMuscles_); });
  connect(groupList_, &QListWidget::itemChanged, this,
          [this](QListWidgetItem* item) { onItemChanged(item, &wantedGroups_); });
  connect(membersBox_, &QCheckBox::toggled, this, changed);
  updateMomentChoice();
}

QStringList PlotSpecPanel::rebuild(const Model* model) {
  coordinates_ = model ? model->coordinates : std::vector<Coordinate>{};
  filling_ = true;
  QStringList notes;
  {
    QSignalBlocker blockCoordinates(coordinateBox_);
    QSignalBlocker blockMoment(momentBox_);
    coordinateBox_->clear();
    momentBox_->clear();
    momentBox_->addItem(tr("(plotted)"), QString());
    if (model) {
      for (const Coordinate& c : model->coordinates) {
        const QString name = QString::fromStdString(c.name);
        coordinateBox_->addItem(name);
        momentBox_->addItem(name, name);
      }
    }
  }
  if (model && !model->coordinates.empty()) {
    int c = model->find_coordinate(wantedCoordinate_);
    if (c < 0) {
      if (!wantedCoordinate_.empty()) {
        notes << tr("The model has no coordinate %1: plotting versus %2")
                     .arg(QString::fromStdString(wantedCoordinate_),
                          QString::fromStdString(model->coordinates[0].name));
      }
      c = 0;
      wantedCoordinate_ = model->coordinates[0].name;
      showRange(model->coordinates[0]);
    }
    coordinateBox_->setCurrentIndex(c);
    int about = momentBox_->findData(QString::fromStdString(wantedMomentCoordinate_));
    if (about < 0) {
      notes << tr("The model has no coordinate %1: moments are now about the plotted coordinate")
                   .arg(QString::fromStdString(wantedMomentCoordinate_));
      wantedMomentCoordinate_.clear();
      about = 0;
    }
    momentBox_->setCurrentIndex(about);
  }

  if (!model) {
    // Nothing to compare with: the choices wait, unchanged, for the next model.
    QSignalBlocker blockMuscles(muscleList_);
    QSignalBlocker blockGroups(groupList_);
    muscleList_->clear();
    groupList_->clear();
    filling_ = false;
    return notes;
  }
  std::vector<std::string> muscles, groups;
  {
    for (const Muscle& m : model->muscles) muscles.push_back(m.name);
    for (const MuscleGroup& g : model->groups) groups.push_back(g.name);
  }
  if (firstModel_ && wantedMuscles_.empty() && wantedGroups_.empty() && !muscles.empty()) {
    wantedMuscles_.insert(muscles.front());  // something to see at once
  }
  firstModel_ = false;
  notes << fillList(muscleList_, muscles, &wantedMuscles_, &missingMuscles_, "muscle");
  notes << fillList(groupList_, groups, &wantedGroups_, &missingGroups_, "group");
  filling_ = false;
  return notes;
}

QStringList PlotSpecPanel::fillList(QListWidget* list, const std::vector<std::string>& names,
                                    std::set<std::string>* wanted, std::set<std::string>* missing,
                                    const char* what) {
  QStringList notes;
  const std::set<std::string> present(names.begin(), names.end());
  std::set<std::string> nowMissing;
  for (const std::string& w : *wanted) {
    if (!present.count(w)) nowMissing.insert(w);
  }
  for (const std::string& w : nowMissing) {
    if (!missing->count(w)) {
      notes << tr("The %1 %2 is no longer in the model: it is left out of the plot")
                   .arg(QLatin1String(what), QString::fromStdString(w));
    }
  }
  for (const std::string& w : *missing) {
    if (present.count(w)) {
      notes << tr("The %1 %2 is back in the plot")
                   .arg(QLatin1String(what), QString::fromStdString(w));
    }
  }
  *missing = nowMissing;
  QSignalBlocker block(list);
  list->clear();
  for (const std::string& name : names) {
    auto* item = new QListWidgetItem(QString::fromStdString(name), list);
    item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsUserCheckable);
    item->setCheckState(wanted->count(name) ? Qt::Checked : Qt::Unchecked);
  }
  return notes;
}

void PlotSpecPanel::onItemChanged(QListWidgetItem* item, std::set<std::string>* wanted) {
  if (filling_) return;
  const std::string name = item->text().toStdString();
  if (item->checkState() == Qt::Checked) {
    wanted->insert(name);
  } else {
    wanted->erase(name);
  }
  emit specChanged();
}

void PlotSpecPanel::onCoordinateChosen() {
  if (filling_) return;
  const int c = coordinateBox_->currentIndex();
  if (c < 0 || c >= static_cast<int>(coordinates_.size())) return;
  wantedCoordinate_ = coordinates_[c].name;
  // A new coordinate: its own range of motion (the joint file's).
  showRange(coordinates_[c]);
  emit specChanged();
}

void PlotSpecPanel::showRange(const Coordinate& coordinate) {
  const bool rotational = coordinate.kind == CoordinateKind::Rotational;
  const double scale = coordinate_units_per_si(coordinate);
  for (QDoubleSpinBox* box : {fromBox_, toBox_}) {
    QSignalBlocker block(box);
    box->setSuffix(rotational ? tr(" deg") : tr(" m"));
    box->setDecimals(rotational ? 2 : 4);
    box->setSingleStep(rotational ? 5.0 : 0.001);
    box->setRange(rotational ? -3600.0 : -100.0, rotational ? 3600.0 : 100.0);
  }
  QSignalBlocker blockFrom(fromBox_);
  QSignalBlocker blockTo(toBox_);
  fromBox_->setValue(coordinate.range_min * scale);
  toBox_->setValue(coordinate.range_max * scale);
}

void PlotSpecPanel::updateMomentChoice() {
  const std::optional<Quantity> q =
      parse_quantity(quantityBox_->currentData().toString().toStdString());
  momentBox_->setEnabled(q && needsMomentCoordinate(*q));
}

PlotSpec PlotSpecPanel::spec() const {
  PlotSpec spec;
  if (coordinates_.empty()) return spec;
  spec.quantity = parse_quantity(quantityBox_->currentData().toString().toStdString())
                      .value_or(Quantity::Moment);
  spec.coordinate = coordinateBox_->currentText().toStdString();
  const int c = coordinateBox_->currentIndex();
  const bool rotational = c >= 0 && c < static_cast<int>(coordinates_.size()) &&
                          coordinates_[c].kind == CoordinateKind::Rotational;
  spec.from = rotational ? degrees_to_radians(fromBox_->value()) : fromBox_->value();
  spec.to = rotational ? degrees_to_radians(toBox_->value()) : toBox_->value();
  spec.points = pointsBox_->value();
  if (needsMomentCoordinate(spec.quantity)) {
    spec.moment_coordinate = momentBox_->currentData().toString().toStdString();
  }
  for (int i = 0; i < muscleList_->count(); ++i) {
    if (muscleList_->item(i)->checkState() == Qt::Checked)
      spec.muscles.push_back(muscleList_->item(i)->text().toStdString());
  }
  for (int i = 0; i < groupList_->count(); ++i) {
    if (groupList_->item(i)->checkState() == Qt::Checked)
      spec.groups.push_back(groupList_->item(i)->text().toStdString());
  }
  spec.group_members = membersBox_->isChecked();
  return spec;
}

}  // namespace reconsim::plot_maker
