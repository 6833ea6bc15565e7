// The plot maker's menus (section 3.3): the dependent variable, the independent
// coordinate and its range (degrees for rotational coordinates, metres for
// translational ones), the coordinate moments are taken about, and the muscles
// and groups to plot (a group as its sum, or each of its members).
//
// The panel remembers the muscles and groups the user chose by name, also while
// an edit has taken them out of the model: spec() leaves them out then, and they
// come back when the muscle does (an undone RemoveMuscle).
#pragma once

#include <QStringList>
#include <QWidget>
#include <set>
#include <string>

#include "reconsim/plot/PlotData.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QListWidget;
class QListWidgetItem;
class QSpinBox;

namespace reconsim::plot_maker {

class PlotSpecPanel : public QWidget {
  Q_OBJECT

 public:
  explicit PlotSpecPanel(QWidget* parent = nullptr);

  // Fills the menus for `model` (nullptr: no model), keeping every choice whose
  // name the model still has. Returns what changed for the user: choices dropped
  // because the model no longer has them, and dropped ones that are back.
  QStringList rebuild(const Model* model);

  // The plot the menus describe (names of the model last given to rebuild(); SI
  // range). Empty of muscles and groups without a model.
  PlotSpec spec() const;

 signals:
  void specChanged();

 private:
  void onCoordinateChosen();
  void showRange(const Coordinate& coordinate);
  void updateMomentChoice();
  void onItemChanged(QListWidgetItem* item, std::set<std::string>* wanted);
  QStringList fillList(QListWidget* list, const std::vector<std::string>& names,
                       std::set<std::string>* wanted, std::set<std::string>* missing,
                       const char* what);

  // The coordinates of the model last given to rebuild() (kinds and ranges, for
  // the range's units): a copy, the session's model may be replaced.
  std::vector<Coordinate> coordinates_;
  QComboBox* quantityBox_;
  QComboBox* coordinateBox_;
  QDoubleSpinBox* fromBox_;
  QDoubleSpinBox* toBox_;
  QSpinBox* pointsBox_;
  QComboBox* momentBox_;
  QListWidget* muscleList_;
  QListWidget* groupList_;
  QCheckBox* membersBox_;
  // The user's choices by name, and those of them the current model lacks.
  std::set<std::string> wantedMuscles_, wantedGroups_;
  std::set<std::string> missingMuscles_, missingGroups_;
  std::string wantedCoordinate_, wantedMomentCoordinate_;
  bool filling_ = false;  // no specChanged() while the menus are being filled
  bool firstModel_ = true;
};

}  // namespace reconsim::plot_maker
